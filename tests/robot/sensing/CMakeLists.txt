# The sensing service's physics-backend logic without DDS: the joint safety path, loop statistics,
# the ground truth summary.
naoloop_test(sensing_tests
  SOURCES joint_safety_test.cpp loop_stats_test.cpp
  LIBS naoloop_sensing_app
  LABELS unit)
