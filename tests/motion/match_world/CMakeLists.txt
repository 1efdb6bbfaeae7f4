# The match world (common/motion/match_world): robots standing, bodies touching, the ball, determinism;
# the walking opponents, on their own and in the world.
naoloop_test(match_world_tests
  SOURCES match_world_test.cpp walking_opponents_test.cpp walking_world_test.cpp
  LIBS naoloop_match_world naoloop_robot naoloop_util
  LABELS unit physics)

# Its LoLA side: two robots served to test clients in this process (sockets, no DDS).
naoloop_test(match_world_lola_tests
  SOURCES world_lola_server_test.cpp
  LIBS naoloop_match_world_lola naoloop_lola naoloop_robot naoloop_util
  LABELS unit physics lola)

# `naoloop sim-world`: help, bad options, a bounded run.
naoloop_test(sim_world_cli_tests SOURCES sim_world_cli_test.cpp LIBS naoloop_util LABELS integration physics)
add_dependencies(sim_world_cli_tests naoloop)

# What the robots' cameras see of the world (field_render through each robot's hidden offsets).
naoloop_test(match_world_cameras_tests
  SOURCES world_cameras_test.cpp
  LIBS naoloop_match_world_cameras naoloop_rig naoloop_util
  LABELS unit physics localization)
