# The report's stability experiments on the physics-simulated NAO: physics + walk + stability in one
# process, lockstep, seeded (no DDS).
naoloop_library(naoloop_stability_experiments
  SOURCES scenario_run.cpp run_metrics.cpp experiments.cpp stability_benchmark.cpp tuning.cpp walk_benchmark.cpp
  PUBLIC_LIBS naoloop_physics naoloop_walk naoloop_walk_engines naoloop_stability naoloop_kinematics
  PRIVATE_LIBS naoloop_util)
