# naoloop-localization's odometry track: which pose moves each frame, restarts found (unit, no DDS traffic).
naoloop_test(localization_odometry_track_tests
  SOURCES odometry_track_test.cpp
  LIBS naoloop_self_localization_app LABELS unit localization)

# naoloop-localization's ball on the wire: the frame's balls in, the ball filter's estimate out (unit).
naoloop_test(localization_ball_wire_tests
  SOURCES ball_wire_test.cpp
  LIBS naoloop_self_localization_app LABELS unit localization)
