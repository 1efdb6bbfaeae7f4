# The ball filter on scripted sightings (unit: one process, no simulator).
naoloop_test(ball_filter_tests
  SOURCES ball_filter_test.cpp
  LIBS naoloop_ball_filter LABELS unit localization)
