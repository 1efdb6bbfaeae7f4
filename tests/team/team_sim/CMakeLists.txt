naoloop_test(team_sim_tests
  SOURCES game_script_test.cpp in_process_run_test.cpp lossy_channel_test.cpp send_policy_test.cpp
          sync_metrics_test.cpp team_plots_test.cpp team_world_test.cpp
  LIBS naoloop_team_sim LABELS unit team)
