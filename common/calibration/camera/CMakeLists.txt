# The one camera model (pinhole with OpenCV distortion, templated for ceres::Jet) and the one board
# model (the checkerboard marker), with their loaders. No OpenCV here.
naoloop_library(naoloop_camera
  SOURCES pinhole_camera.cpp checkerboard.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_util
  PRIVATE_LIBS naoloop_config)
