# The benchmark's judge (unit) and `naoloop bench-localization --quick` end to end (integration: it
# starts the naoloop program; one process, no DDS, about a second of work).
naoloop_test(localization_bench_tests
  SOURCES localization_metrics_test.cpp
  LIBS naoloop_localization_bench naoloop_util LABELS unit localization)
naoloop_test(localization_bench_cli_tests
  SOURCES bench_localization_cli_test.cpp
  LIBS naoloop_util nlohmann_json::nlohmann_json LABELS integration localization)
add_dependencies(localization_bench_cli_tests naoloop)
