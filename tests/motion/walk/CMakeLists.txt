# The walking engine: leg IK round trips, the commanded trajectories through the forward kinematics,
# support switching, the kick, the parameter file.
naoloop_test(walk_tests
  SOURCES leg_ik_test.cpp walk_engine_test.cpp walk_parameters_test.cpp joint_targets_test.cpp
          gyro_odometry_test.cpp fall_detector_test.cpp
  LIBS naoloop_walk naoloop_stability naoloop_kinematics naoloop_util
  LABELS unit walk)

# The engine and the balance controllers closing the loop on the physics-simulated NAO (in process).
add_library(naoloop_walk_closed_loop STATIC closed_loop.cpp)
target_include_directories(naoloop_walk_closed_loop PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_compile_options(naoloop_walk_closed_loop PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(naoloop_walk_closed_loop PUBLIC naoloop_walk naoloop_stability naoloop_physics)
naoloop_test(walk_physics_tests
  SOURCES walk_physics_test.cpp
  LIBS naoloop_walk_closed_loop
  LABELS unit walk physics)

# Tool: the fastest forward speed each controller keeps up for 30 s (tests/motion/walk/README.md).
add_executable(walk_speed_search walk_speed_search.cpp)
set_target_properties(walk_speed_search PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_compile_options(walk_speed_search PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(walk_speed_search PRIVATE naoloop_walk_closed_loop)
