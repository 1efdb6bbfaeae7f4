naoloop_test(behaviour_tests
  SOURCES ball_play_test.cpp behaviour_test.cpp keeper_test.cpp walk_to_pose_test.cpp
  LIBS naoloop_behaviour LABELS unit behaviour)
