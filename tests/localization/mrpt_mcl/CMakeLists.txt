# MRPT's Monte Carlo localization behind its adapter (unit: one process): the map and the observation
# MRPT holds, and the filter on a scripted walk of the benchmark's world.
naoloop_test(localization_mrpt_mcl_tests
  SOURCES mrpt_mcl_test.cpp
  LIBS naoloop_mrpt_mcl naoloop_localization_bench naoloop_util LABELS unit localization)
