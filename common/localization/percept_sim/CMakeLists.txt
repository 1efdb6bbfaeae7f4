# The benchmarks' world: scripted walks, simulated odometry and camera percepts (no DDS).
naoloop_library(naoloop_percept_sim
  SOURCES scripted_walk.cpp odometry_sim.cpp camera_sim.cpp ball_script.cpp
  PUBLIC_LIBS naoloop_percepts naoloop_field naoloop_kinematics naoloop_camera)
