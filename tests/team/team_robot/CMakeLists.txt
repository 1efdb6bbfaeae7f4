naoloop_test(team_robot_tests
  SOURCES team_robot_test.cpp
  LIBS naoloop_team_robot LABELS unit team)
