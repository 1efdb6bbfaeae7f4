# Pinhole camera with OpenCV distortion (templated for ceres::Jet) and the checkerboard marker.
naoloop_library(naoloop_camera
  SOURCES pinhole_camera.cpp checkerboard.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS yaml-cpp naoloop_util)
