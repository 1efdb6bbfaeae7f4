naoloop_test(localization_percept_sim_tests
  SOURCES scripted_walk_test.cpp odometry_sim_test.cpp camera_sim_test.cpp ball_script_test.cpp
  LIBS naoloop_percept_sim naoloop_util LABELS unit localization)
