naoloop_test(calibration_tests
  SOURCES samples_test.cpp residual_test.cpp solver_test.cpp export_test.cpp
  LIBS naoloop_calibration opencv_core opencv_calib3d yaml-cpp nlohmann_json::nlohmann_json
  LABELS unit calibration)

# `naoloop fk` and `naoloop solve` as a user runs them.
naoloop_test(calibration_cli_tests
  SOURCES cli_test.cpp
  LIBS naoloop_calibration nlohmann_json::nlohmann_json
  LABELS integration calibration)
add_dependencies(calibration_cli_tests naoloop)

add_executable(calibration_benchmark calibration_benchmark.cpp)
target_compile_options(calibration_benchmark PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(calibration_benchmark PRIVATE naoloop_calibration)
