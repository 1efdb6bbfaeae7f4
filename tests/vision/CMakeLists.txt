# Vision tests (ctest) and the detector benchmark (a plain executable, not run by ctest).
naoloop_test(vision_tests
  SOURCES renderer_test.cpp detector_test.cpp marker_tool_test.cpp
  LIBS naoloop_vision nlohmann_json::nlohmann_json
  LABELS unit vision)

add_executable(vision_bench vision_bench.cpp)
target_compile_options(vision_bench PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(vision_bench PRIVATE naoloop_vision CLI11::CLI11 nlohmann_json::nlohmann_json)
