# Calibration data: parameters, settings, set-up and samples, the plain types every side shares.
# No Ceres: the robot side links this and not the solver (naoloop_calibration).
naoloop_library(naoloop_calibration_data
  SOURCES parameters.cpp settings.cpp samples.cpp sample_checks.cpp
  PUBLIC_LIBS naoloop_kinematics naoloop_camera naoloop_robot Eigen3::Eigen
  PRIVATE_LIBS naoloop_config naoloop_util yaml-cpp nlohmann_json::nlohmann_json)
