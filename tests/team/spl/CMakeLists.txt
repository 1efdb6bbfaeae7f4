naoloop_test(spl_tests
  SOURCES game_control_data_test.cpp return_data_test.cpp team_message_test.cpp message_budget_test.cpp
          teammate_table_common_test.cpp udp_socket_test.cpp
  LIBS naoloop_spl
  LABELS unit spl)

naoloop_test(team_coordination_tests
  SOURCES team_relay_test.cpp
  LIBS naoloop_team_coordination_app naoloop_team_sim
  LABELS unit spl team)
