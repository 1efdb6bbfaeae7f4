# The localization benchmark: scenarios, runs of every method on the same simulated worlds, the
# judge's figures, JSON and pictures (no DDS).
naoloop_library(naoloop_localization_bench
  SOURCES scenarios.cpp localization_run.cpp localization_metrics.cpp localization_benchmark.cpp localization_plots.cpp
  PUBLIC_LIBS naoloop_amcl naoloop_mrpt_mcl naoloop_percept_sim naoloop_percepts naoloop_field naoloop_offsets
              nlohmann_json::nlohmann_json naoloop_plot)
