naoloop_test(team_claims_tests
  SOURCES claims_message_test.cpp claims_robot_test.cpp claims_send_policy_test.cpp leader_claim_test.cpp
          posts_epoch_test.cpp
  LIBS naoloop_team_claims LABELS unit team)
