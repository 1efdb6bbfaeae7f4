naoloop_test(integration_tests
  SOURCES sensing_integration_test.cpp offsets_integration_test.cpp
  LIBS naoloop_util naoloop_dds naoloop_offsets nlohmann_json::nlohmann_json
  LABELS integration)
# The processes under test must be built first.
add_dependencies(integration_tests naoloop naoloop-sensing)

naoloop_test(station_integration_tests
  SOURCES station_integration_test.cpp
  LIBS naoloop_util nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(station_integration_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)
