// One controller through every experiment of an ExperimentPlan (experiments.h): the figures
// `naoloop bench-stability` prints and writes, per controller.
//
//   max_impulse_ns     largest impulse survived on every seed, by bisection: walking in place from the
//                      front and the back, and from the side during the kick
//   settle_s, peak_torso_rad, rms_torso_rad   medians over the walk-in-place impulse runs (every fixed
//                      magnitude, both directions, every seed; a fall scores the window's length)
//   falls / runs       over the runs of fixed settings: walk-in-place impulses, the kick impulse, the
//                      obstacle, every slope up and down (the searches look for falls and are not counted)
//   max_speed_mps, incline_deg_survived  experiments.h
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "motion/stability_experiments/experiments.h"

namespace naoloop::stability_experiments {

struct ControllerSummary {
  std::string controller;
  double max_impulse_front_ns = 0, max_impulse_back_ns = 0, max_impulse_side_kick_ns = 0;
  double settle_s = 0, peak_torso_rad = 0, rms_torso_rad = 0;
  double kick_peak_torso_rad = 0, kick_settle_s = 0;          // the fixed kick impulse (median)
  double obstacle_peak_torso_rad = 0, obstacle_settle_s = 0;  // the obstacle (median)
  int obstacle_falls = 0, kick_falls = 0, incline_falls = 0, impulse_falls = 0;
  int falls = 0, runs = 0;
  double max_speed_mps = 0, incline_deg_survived = 0;
  // Traces of the first seed (the figures): walk-in-place impulses from the front by magnitude, the kick.
  std::map<double, Trace> front_traces;
  Trace kick_trace;
};

struct BenchmarkParts {  // which parts to run (all by default)
  bool impulses = true, bisection = true, kick = true, obstacle = true, incline = true, speed = true;
};

double median(std::vector<double> values);

// progress(text): one line per finished part (stderr in the tool).
ControllerSummary run_benchmark(const ExperimentPlan& plan, const std::string& name,
                                const ControllerFactory& controller, const RunSettings& settings,
                                const BenchmarkParts& parts = {},
                                const std::function<void(const std::string&)>& progress = {});

}  // namespace naoloop::stability_experiments
