# The `naoloop` user tool: one executable, one cmd_<name>.cpp per subcommand.
file(GLOB NAOLOOP_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
if(NOT TARGET naoloop_team_sim OR NOT TARGET naoloop_team_coordination_app)
  list(REMOVE_ITEM NAOLOOP_CMD_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_sim_team.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_bench_team.cpp)
endif()
# Everything but main() is one object library: the executable is main.cpp on top of it, and the tests
# that walk the whole command tree (tests/cli) link the same objects, registrars included.
add_library(naoloop_commands OBJECT command.cpp executable_dir.cpp station_cli.cpp recorded_samples.cpp ${NAOLOOP_CMD_SOURCES})
target_compile_options(naoloop_commands PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(naoloop main.cpp)
target_compile_options(naoloop PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop PRIVATE naoloop_commands)
target_link_libraries(naoloop_commands PUBLIC naoloop_dds naoloop_wire naoloop_offsets naoloop_robot naoloop_util naoloop_plot CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(lib naoloop_kinematics naoloop_camera naoloop_calibration naoloop_pose_planning naoloop_vision naoloop_recording naoloop_dds_raw naoloop_station naoloop_rig naoloop_report
    naoloop_physics naoloop_walk naoloop_stability naoloop_team naoloop_spl naoloop_team_sim
    naoloop_stability_experiments naoloop_lola naoloop_v4l2 naoloop_security
    naoloop_sensing_app)
  if(TARGET ${lib})
    target_link_libraries(naoloop_commands PUBLIC ${lib})
  endif()
endforeach()
target_sources(naoloop_commands PRIVATE motion_loop_run.cpp)
target_sources(naoloop_commands PRIVATE backlash_cli.cpp)
target_sources(naoloop_commands PRIVATE dds_bench.cpp)
if(TARGET naoloop_lola)
  target_sources(naoloop_commands PRIVATE demo_lola.cpp)
endif()
# Team simulation over DDS (sim-team, bench-team): the relay and the run beside the commands.
if(TARGET naoloop_team_coordination_app AND TARGET naoloop_team_sim)
  target_sources(naoloop_commands PRIVATE team_relay.cpp sim_team_run.cpp sim_team_report.cpp)
  target_link_libraries(naoloop_commands PUBLIC naoloop_team_coordination_app)
  add_dependencies(naoloop naoloop-team)
endif()
# Pushes on a simulated robot (push, demo-walk --push-at-s), the demo-walk recording and `bag plot`.
target_sources(naoloop_commands PRIVATE push_sender.cpp run_recording.cpp bag_plot.cpp field_path.cpp)
