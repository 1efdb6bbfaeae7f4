# The match world: N MuJoCo NAOs, the opponents and the ball in one model, in lockstep (no DDS, no
# sockets); its LoLA side, one socket per robot (naoloop_match_world_lola).
naoloop_library(naoloop_match_world
  SOURCES match_world_config.cpp walking_opponents.cpp world_scene.cpp match_world.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_physics naoloop_util
  PRIVATE_LIBS naoloop_kinematics naoloop_robot mujoco::mujoco)

# Its LoLA side: one socket per robot (fakes::LolaPort), the lockstep.
naoloop_library(naoloop_match_world_lola
  SOURCES world_lola_server.cpp
  PUBLIC_LIBS naoloop_match_world naoloop_robot_io_fakes naoloop_util
  PRIVATE_LIBS nlohmann_json::nlohmann_json)

# What each robot's cameras see (common/localization/field_render), through its hidden camera offsets.
naoloop_library(naoloop_match_world_cameras
  SOURCES world_cameras.cpp
  PUBLIC_LIBS naoloop_match_world naoloop_field_render naoloop_field naoloop_kinematics naoloop_camera
              naoloop_calibration_data
  PRIVATE_LIBS naoloop_rig naoloop_robot)
