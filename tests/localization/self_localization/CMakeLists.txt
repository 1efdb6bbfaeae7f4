# naoloop-localization's odometry track: which pose moves each frame, restarts found (unit, no DDS traffic).
naoloop_test(localization_odometry_track_tests
  SOURCES odometry_track_test.cpp
  LIBS naoloop_self_localization_app LABELS unit localization)
