# Calibration data: parameters, settings, set-up and samples, the plain types every side shares.
# No Ceres: the robot side links this and not the solver (naoloop_calibration).
naoloop_library(naoloop_calibration_data
  SOURCES parameters.cpp settings.cpp samples.cpp sample_checks.cpp
  PUBLIC_LIBS naoloop_kinematics naoloop_camera naoloop_robot Eigen3::Eigen
  PRIVATE_LIBS naoloop_config naoloop_util yaml-cpp nlohmann_json::nlohmann_json)

# Calibration core: residual functors, the Ceres solver, uncertainty, synthetic samples and exports.
# A plain library: no DDS. Its data (parameters, settings, samples) is naoloop_calibration_data.
find_package(tinyxml2 REQUIRED)  # comes with libfastrtps-dev (libtinyxml2-dev)
naoloop_library(naoloop_calibration
  SOURCES calibrator.cpp synthetic.cpp ground_projection.cpp task_accuracy.cpp exports.cpp
          backlash.cpp backlash_solve.cpp stage_report.cpp
  PUBLIC_LIBS naoloop_calibration_data naoloop_kinematics naoloop_camera naoloop_robot Ceres::ceres Eigen3::Eigen
  PRIVATE_LIBS naoloop_config naoloop_util yaml-cpp nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
