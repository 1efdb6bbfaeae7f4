# Balance controllers: outputs for given inputs, signs checked through the kinematics, YAML errors.
naoloop_test(stability_tests
  SOURCES balance_controller_test.cpp baseline_controllers_test.cpp
  LIBS naoloop_stability naoloop_kinematics naoloop_config naoloop_util
  LABELS unit stability)
