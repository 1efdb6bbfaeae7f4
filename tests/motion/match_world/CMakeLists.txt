# The match world (common/motion/match_world): robots standing, bodies touching, the ball, determinism.
naoloop_test(match_world_tests
  SOURCES match_world_test.cpp
  LIBS naoloop_match_world naoloop_robot naoloop_util
  LABELS unit physics)
