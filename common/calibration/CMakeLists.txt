# Calibration core: parameters, residual functors, the Ceres solver, uncertainty, synthetic samples
# and exports. A plain library: no DDS.
find_package(tinyxml2 REQUIRED)  # comes with libfastrtps-dev (libtinyxml2-dev)
naoloop_library(naoloop_calibration
  SOURCES parameters.cpp samples.cpp sample_checks.cpp settings.cpp calibrator.cpp synthetic.cpp ground_projection.cpp task_accuracy.cpp exports.cpp
  PUBLIC_LIBS naoloop_kinematics naoloop_camera naoloop_robot Ceres::ceres Eigen3::Eigen
  PRIVATE_LIBS naoloop_util yaml-cpp nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
