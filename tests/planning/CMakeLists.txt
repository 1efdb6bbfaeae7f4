# Observability, pose planning and accuracy benchmark tests. The CLI tests run build/bin/naoloop
# when it has been built (skipped otherwise).
naoloop_test(planning_test
  SOURCES observability_test.cpp planner_test.cpp benchmark_test.cpp cli_test.cpp
  LIBS naoloop_planning nlohmann_json::nlohmann_json
  LABELS planning)
