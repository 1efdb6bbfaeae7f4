# Recording tests: the MCAP library (unit), the record/replay/bag commands as processes
# (integration), and the recording benchmark, which ctest runs only in its --quick form.
find_package(ZLIB REQUIRED)

# The Node.js checker runs from the build tree, where deploy/setup.sh installs its npm packages
# (`npm ci` beside the copied package-lock.json).
set(NAOLOOP_RECORDING_JS_DIR ${CMAKE_CURRENT_BINARY_DIR}/js)
foreach(name package.json package-lock.json check_mcap.mjs)
  configure_file(js/${name} ${NAOLOOP_RECORDING_JS_DIR}/${name} COPYONLY)
endforeach()

naoloop_test(recording_tests
  SOURCES mcap_test.cpp file_sink_test.cpp chunk_buffer_test.cpp chunk_group_test.cpp
  LIBS naoloop_recording naoloop_dds naoloop_util ZLIB::ZLIB
  LABELS unit recording)
target_compile_definitions(recording_tests PRIVATE NAOLOOP_RECORDING_JS_DIR="${NAOLOOP_RECORDING_JS_DIR}")

naoloop_test(recording_process_tests
  SOURCES recording_process_test.cpp
  LIBS naoloop_dds_raw naoloop_recording naoloop_dds naoloop_util ZLIB::ZLIB
  LABELS integration recording)
target_compile_definitions(recording_process_tests PRIVATE NAOLOOP_RECORDING_JS_DIR="${NAOLOOP_RECORDING_JS_DIR}")
add_dependencies(recording_process_tests naoloop)

add_executable(recording_benchmark recording_benchmark.cpp)
target_compile_options(recording_benchmark PRIVATE ${NAOLOOP_WARNINGS})
# The second data set's frames come from a video: OpenCV reads it, vision's YUYV conversion packs it.
target_link_libraries(recording_benchmark PRIVATE naoloop_dds_raw naoloop_recording naoloop_dds naoloop_vision
                      opencv_videoio opencv_imgproc CLI11::CLI11)

naoloop_test(recording_benchmark_quick_tests
  SOURCES recording_benchmark_quick_test.cpp
  LABELS integration recording dds)
target_compile_definitions(recording_benchmark_quick_tests
  PRIVATE NAOLOOP_RECORDING_BENCHMARK="$<TARGET_FILE:recording_benchmark>")
add_dependencies(recording_benchmark_quick_tests recording_benchmark)

# `naoloop solve --from`: the samples of a recording (common/calibration/wire).
naoloop_test(recorded_samples_tests
  SOURCES recorded_samples_test.cpp
  LIBS naoloop_recorded_samples naoloop_station naoloop_recording naoloop_dds naoloop_util ZLIB::ZLIB
  LABELS unit recording)
target_compile_definitions(recorded_samples_tests PRIVATE NAOLOOP_RECORDING_JS_DIR="${NAOLOOP_RECORDING_JS_DIR}")

# The demo recorded, checked by the Node reader, replayed into echo and solved again (real processes).
naoloop_test(demo_recording_tests
  SOURCES demo_recording_test.cpp
  LIBS naoloop_recording naoloop_dds naoloop_util ZLIB::ZLIB
  LABELS integration recording)
target_compile_definitions(demo_recording_tests PRIVATE NAOLOOP_RECORDING_JS_DIR="${NAOLOOP_RECORDING_JS_DIR}")
add_dependencies(demo_recording_tests naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)
