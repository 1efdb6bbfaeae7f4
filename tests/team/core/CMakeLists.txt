naoloop_test(team_tests
  SOURCES assignment_test.cpp auction_test.cpp formation_test.cpp min_max_assignment_test.cpp
          task_assigner_test.cpp travel_cost_test.cpp
  LIBS naoloop_team naoloop_util LABELS unit team)
