# One robot's self-localization: the game's resets, the odometry's motion between frames, and the
# whole locator on the benchmark's simulated walk (unit: one process, seconds of simulated walking).
naoloop_test(localization_self_locator_tests
  SOURCES game_resets_test.cpp self_locator_test.cpp
  LIBS naoloop_self_locator naoloop_localization_bench naoloop_util LABELS unit localization)
