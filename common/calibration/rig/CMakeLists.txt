# The simulated robot in the calibration template (the test rig behind the sensing service's sim
# backend). It needs the robot model and the calibration data (no solver).
naoloop_library(naoloop_rig SOURCES template_robot.cpp
  PUBLIC_LIBS naoloop_robot naoloop_kinematics naoloop_calibration_data PRIVATE_LIBS naoloop_config)
