# naoloop-behaviour's conversions: the checks on every sample, the team ball behind the Leader's target
# (unit, no DDS traffic).
naoloop_test(behaviour_wire_tests
  SOURCES behaviour_wire_test.cpp
  LIBS naoloop_behaviour_control_app LABELS unit behaviour)
