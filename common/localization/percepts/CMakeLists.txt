# Percepts on the ground in the robot frame with a covariance: the camera above the ground, the
# Jacobians of the ground point, the calibration-aware and the fixed covariance model.
naoloop_library(naoloop_percepts
  SOURCES ground_camera.cpp ground_jacobians.cpp covariance_model.cpp percept.cpp percept_models_file.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_camera naoloop_kinematics naoloop_offsets naoloop_field
  PRIVATE_LIBS naoloop_config naoloop_util)
