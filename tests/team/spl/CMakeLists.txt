naoloop_test(spl_tests
  SOURCES game_control_data_test.cpp return_data_test.cpp team_message_test.cpp message_budget_test.cpp
          udp_socket_test.cpp
  LIBS naoloop_spl
  LABELS unit spl)

if(TARGET naoloop_team_coordination_app)
  naoloop_test(team_coordination_tests
    SOURCES teammate_table_test.cpp team_relay_test.cpp ${CMAKE_SOURCE_DIR}/services/naoloop/team_relay.cpp
    LIBS naoloop_team_coordination_app
    LABELS unit spl team)
  target_include_directories(team_coordination_tests PRIVATE ${CMAKE_SOURCE_DIR}/services/naoloop)
endif()
