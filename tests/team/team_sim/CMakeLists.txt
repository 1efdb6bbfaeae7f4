naoloop_test(team_sim_tests
  SOURCES game_script_test.cpp in_process_run_test.cpp lossy_channel_test.cpp
          sync_metrics_test.cpp team_plots_test.cpp team_world_test.cpp
  LIBS naoloop_team_sim LABELS unit team)

# The in-process benchmark's driver (not a test): team_sim_bench --seeds N --json OUT.
add_executable(team_sim_bench team_bench_main.cpp)
target_compile_options(team_sim_bench PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(team_sim_bench PRIVATE naoloop_team_sim)
set_target_properties(team_sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
