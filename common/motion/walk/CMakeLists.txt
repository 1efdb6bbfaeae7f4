# The walking engine: open-loop gait (after rUNSWift's Walk2014), leg IK, kick (no DDS, no MuJoCo).
naoloop_library(naoloop_walk
  SOURCES leg_ik.cpp joint_targets.cpp gait_step.cpp kick_motion.cpp walk_parameters.cpp walk_engine.cpp
          gyro_odometry.cpp odometry_scale.cpp fall_detector.cpp
  PUBLIC_LIBS naoloop_kinematics naoloop_robot naoloop_stability
  PRIVATE_LIBS naoloop_config naoloop_util)
