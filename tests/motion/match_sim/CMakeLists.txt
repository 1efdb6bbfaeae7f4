# The simulated match's referee and judge on made-up truths (no world, no processes, no DDS traffic).
naoloop_test(match_referee_judge_tests
  SOURCES match_referee_judge_test.cpp
  LIBS naoloop_match_run
  LABELS unit match)
