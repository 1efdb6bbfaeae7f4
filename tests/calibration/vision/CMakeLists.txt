# Vision tests (ctest) and the detector benchmark (a plain executable, not run by ctest).
naoloop_test(vision_tests
  SOURCES renderer_test.cpp detector_test.cpp marker_tool_test.cpp image_file_test.cpp image_decode_test.cpp
  LIBS naoloop_vision nlohmann_json::nlohmann_json JPEG::JPEG PNG::PNG
  LABELS unit vision)

add_executable(vision_bench vision_bench.cpp)
target_compile_options(vision_bench PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(vision_bench PRIVATE naoloop_vision CLI11::CLI11 nlohmann_json::nlohmann_json)

# `naoloop detect` run as a process (exit codes and messages for damaged images).
naoloop_test(vision_cli_tests
  SOURCES detect_cli_test.cpp
  LIBS opencv_imgcodecs
  LABELS integration vision)
add_dependencies(vision_cli_tests naoloop)
