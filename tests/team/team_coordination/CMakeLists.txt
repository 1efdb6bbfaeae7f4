# naoloop-team's samples on the wire: the teammates' ball for the localization (unit, no DDS traffic).
naoloop_test(team_wire_tests
  SOURCES team_ball_wire_test.cpp
  LIBS naoloop_team_coordination_app LABELS unit team)
