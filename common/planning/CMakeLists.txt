# Calibration poses: pose files, inverse kinematics and visibility checks.
naoloop_library(naoloop_planning SOURCES pose_file.cpp
  PUBLIC_LIBS naoloop_calibration naoloop_kinematics naoloop_robot PRIVATE_LIBS naoloop_util yaml-cpp)
