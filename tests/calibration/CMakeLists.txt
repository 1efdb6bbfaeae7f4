# Calibration core tests (kinematics, camera, residuals, solver, exports) and the benchmark.
naoloop_test(calibration_test
  SOURCES kinematics_test.cpp camera_test.cpp samples_test.cpp residual_test.cpp solver_test.cpp export_test.cpp
          cli_test.cpp
  LIBS naoloop_calibration opencv_core opencv_calib3d yaml-cpp nlohmann_json::nlohmann_json
  LABELS calibration)

# Accuracy and timing benchmark (not a test): automatic against numeric derivatives on the same
# samples, convergence rate from random offsets, ground error of the top camera.
add_executable(calibration_benchmark calibration_benchmark.cpp)
target_compile_options(calibration_benchmark PRIVATE ${NAOLOOP_WARNINGS})
target_link_libraries(calibration_benchmark PRIVATE naoloop_calibration)
