# Observability, pose planning and the accuracy benchmark.
naoloop_test(planning_tests
  SOURCES observability_test.cpp planner_test.cpp benchmark_test.cpp
  LIBS naoloop_pose_planning nlohmann_json::nlohmann_json
  LABELS unit planning)

# `naoloop observe`, `plan-poses` and `bench-accuracy` as a user runs them.
naoloop_test(planning_cli_tests
  SOURCES cli_test.cpp
  LIBS naoloop_pose_planning nlohmann_json::nlohmann_json
  LABELS integration planning)
add_dependencies(planning_cli_tests naoloop)
