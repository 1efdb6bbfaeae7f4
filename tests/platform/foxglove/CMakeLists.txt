# naoloop view and the Foxglove native channels, checked by an independent Node.js client.
# The client runs from the build tree, where deploy/setup.sh installs its npm packages (`npm ci`
# beside the copied package-lock.json).
set(NAOLOOP_FOXGLOVE_JS_DIR ${CMAKE_CURRENT_BINARY_DIR}/js)
foreach(name package.json package-lock.json check_view.mjs check_native_mcap.mjs)
  configure_file(js/${name} ${NAOLOOP_FOXGLOVE_JS_DIR}/${name} COPYONLY)
endforeach()

naoloop_test(foxglove_tests
  SOURCES foxglove_native_test.cpp
  LIBS naoloop_foxglove naoloop_foxglove_ws naoloop_recording naoloop_dds
  LABELS unit foxglove)

# naoloop view and record --foxglove as processes, checked by the Node client (integration).
naoloop_test(view_process_tests
  SOURCES view_process_test.cpp
  LIBS naoloop_dds naoloop_util
  LABELS integration foxglove dds)
target_compile_definitions(view_process_tests PRIVATE NAOLOOP_FOXGLOVE_JS_DIR="${NAOLOOP_FOXGLOVE_JS_DIR}")
add_dependencies(view_process_tests naoloop)

# The live view's targets (latency, four clients on both cameras, a client that never reads);
# ctest runs only its --quick form and checks that it ran, not the figures.
add_executable(view_benchmark view_benchmark.cpp)
target_compile_options(view_benchmark PRIVATE ${NAOLOOP_WARNINGS})
target_include_directories(view_benchmark PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(view_benchmark PRIVATE NAOLOOP_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
target_link_libraries(view_benchmark PRIVATE naoloop_dds naoloop_recording naoloop_util naoloop_test_support Boost::headers CLI11::CLI11)
add_dependencies(view_benchmark naoloop)

naoloop_test(view_benchmark_quick_tests
  SOURCES view_benchmark_quick_test.cpp
  LABELS integration foxglove dds)
target_compile_definitions(view_benchmark_quick_tests PRIVATE NAOLOOP_VIEW_BENCHMARK="$<TARGET_FILE:view_benchmark>")
add_dependencies(view_benchmark_quick_tests view_benchmark)
