add_library(naoloop_team_coordination_app STATIC team_app.cpp game_controller_link.cpp team_bridge.cpp
            team_wire.cpp)
target_compile_options(naoloop_team_coordination_app PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(naoloop_team_coordination_app PUBLIC ${CMAKE_SOURCE_DIR}/services)
target_link_libraries(naoloop_team_coordination_app PUBLIC naoloop_dds naoloop_spl naoloop_team naoloop_team_robot naoloop_util PRIVATE nlohmann_json::nlohmann_json)

add_executable(naoloop-team main.cpp)
target_compile_options(naoloop-team PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop-team PRIVATE naoloop_team_coordination_app CLI11::CLI11 nlohmann_json::nlohmann_json)

# `naoloop sim-team` and `bench-team`: five naoloop-team processes in the team simulation over DDS,
# and what a run writes (sim_team_run.h, sim_team_report.h).
add_library(naoloop_sim_team_run STATIC sim_team_run.cpp sim_team_report.cpp)
target_compile_options(naoloop_sim_team_run PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_sim_team_run PUBLIC naoloop_team_coordination_app naoloop_team_sim naoloop_launch)
