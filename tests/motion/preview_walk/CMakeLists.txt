# The ZMP preview controller: the Riccati solution, its gains, tracking a footstep reference.
naoloop_test(preview_walk_tests
  SOURCES preview_controller_test.cpp com_preview_test.cpp footstep_planner_test.cpp swing_trajectory_test.cpp capture_step_test.cpp
          zmp_observer_test.cpp
  LIBS naoloop_preview_walk
  LABELS unit walk)
