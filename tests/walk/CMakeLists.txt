# The walking engine: leg IK round trips, the commanded trajectories through the forward kinematics,
# support switching, the kick, the parameter file.
naoloop_test(walk_tests
  SOURCES leg_ik_test.cpp walk_engine_test.cpp walk_parameters_test.cpp
  LIBS naoloop_walk naoloop_stability naoloop_kinematics naoloop_util
  LABELS unit walk)
