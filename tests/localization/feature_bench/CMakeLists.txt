# The judge (unit) and `naoloop bench-features --quick` end to end (integration: it starts the
# naoloop program; one process, no DDS, a few seconds of rendering).
naoloop_test(feature_bench_tests
  SOURCES feature_judge_test.cpp
  LIBS naoloop_feature_bench naoloop_util LABELS unit localization)
naoloop_test(feature_bench_cli_tests
  SOURCES bench_features_cli_test.cpp
  LIBS naoloop_util nlohmann_json::nlohmann_json LABELS integration localization)
add_dependencies(feature_bench_cli_tests naoloop)
