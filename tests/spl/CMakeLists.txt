naoloop_test(spl_tests
  SOURCES game_control_data_test.cpp return_data_test.cpp team_message_test.cpp message_budget_test.cpp
          udp_socket_test.cpp
  LIBS naoloop_spl
  LABELS unit spl)
