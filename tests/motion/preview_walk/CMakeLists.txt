# The ZMP preview controller: the Riccati solution, its gains, tracking a footstep reference; the engine
# that runs it with the leg IK.
naoloop_test(preview_walk_tests
  SOURCES preview_controller_test.cpp com_preview_test.cpp footstep_planner_test.cpp swing_trajectory_test.cpp capture_step_test.cpp
          zmp_observer_test.cpp preview_walk_engine_test.cpp preview_walk_observer_test.cpp
  LIBS naoloop_preview_walk naoloop_kinematics naoloop_util
  LABELS unit walk)
