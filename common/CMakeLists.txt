# Plain libraries: the algorithms know nothing of DDS (only dds/ does).
# Helper to declare a project library with the project's warnings.
function(naoloop_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/common)
  target_compile_options(${name} PRIVATE ${NAOLOOP_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
endfunction()

# One folder per system; each system's CMakeLists adds its libraries in dependency order.
add_subdirectory(platform)     # util, config, robot, kinematics, dds, recording, security, plot, launch
add_subdirectory(calibration)  # camera, core, vision, wire, offsets, rig, pose_planning, report
add_subdirectory(motion)       # physics, walk, preview_walk, stability, stability_experiments
add_subdirectory(team)         # core, spl, team_sim
add_subdirectory(robot_io)     # lola, v4l2, fakes (test doubles)
add_subdirectory(localization) # field, percepts, percept_sim, amcl, localization_bench
add_subdirectory(behaviour)    # core: pose, team decision and game state to a walk request
