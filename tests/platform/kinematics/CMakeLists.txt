naoloop_test(kinematics_tests
  SOURCES kinematics_test.cpp
  LIBS naoloop_calibration naoloop_kinematics naoloop_util
  LABELS unit kinematics)
