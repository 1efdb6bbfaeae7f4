# The sensing service's physics-backend logic without DDS: the command watchdog, loop statistics,
# the ground truth summary.
naoloop_test(sensing_tests
  SOURCES command_watchdog_test.cpp loop_stats_test.cpp
  LIBS naoloop_sensing_app
  LABELS unit)
