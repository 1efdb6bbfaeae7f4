// The walk benchmark (`naoloop bench-walk`): one walking engine on the physics-simulated NAO (lockstep,
// seeded, in process; scenario_run.h), with a balance controller, through these runs. Every run stands
// for stand_s (stand-up included), then holds one request for hold_s. A run falls when the judge's
// ground truth says so. Figures, each the worst over the seeds:
//
//   forward_mps, backward_mps, sideways_mps  the fastest speed over the ground (the torso's displacement
//             along the start heading's x, -x or y, over hold_s; the worst seed) among the ladder's
//             commanded speeds held on every seed (the ladder stops at the first speed that falls)
//   turn_rad_s  the same for turning in place: the ground-truth heading change over hold_s
//   heading_drift_rad  |heading change| over the forward walk at that speed
//   speed_ratio  forward_mps / the commanded speed
//   zmp_in_support  fraction of the single-support cycles of that forward walk with the measured ZMP (the
//             FSRs' centre of pressure through the engine's planned sole poses) inside the support sole's
//             polygon (the preview walk's foot outline); zmp_rms_mm  RMS of measured - planned ZMP over
//             its walking cycles. Engines that plan no ZMP (walk2014): NaN (null in the JSON).
//   max_impulse_ns  the largest push (bisection on [0, bisect_max_ns]) survived on every seed walking at
//             impulse_speed_mps: from the front (force -x), the back (+x), the side (+y), push_s long,
//             impulse_walk_s after the walk starts, then impulse_after_s more
//   cycle_us  CPU time of one engine step, measured on an ideal robot (joints follow the targets)
//             walking at impulse_speed_mps for timing_cycles cycles (the thread's CPU clock)
//   falls / runs  over every run made
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "motion/stability_experiments/scenario_run.h"

namespace naoloop::stability_experiments {

struct SpeedLadder {
  double start = 0.1, step = 0.05, max = 0.5;
};

struct WalkBenchPlan {
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  double stand_s = 1.5;
  double hold_s = 60.0;
  SpeedLadder forward{0.15, 0.05, 0.5}, backward{0.1, 0.05, 0.4}, sideways{0.05, 0.05, 0.3};
  SpeedLadder turn{0.5, 0.25, 3.0};
  double impulse_speed_mps = 0.2;
  double impulse_walk_s = 3.0, impulse_after_s = 3.0, push_s = 0.1;
  double bisect_max_ns = 8.0;
  int bisect_iterations = 4;
  int timing_cycles = 3000;
  static WalkBenchPlan full() { return {}; }
  static WalkBenchPlan quick();  // one seed, 30 s holds, coarser ladders and bisection
};

// The traces of the fastest forward walk of the first seed (the figures).
struct WalkTrace {
  std::vector<double> time_s;
  std::vector<double> com_x_m, com_y_m, zmp_ref_x_m, zmp_ref_y_m, zmp_x_m,
      zmp_y_m;                                                   // engine's, odometry frame
  std::vector<double> left_x_m, left_y_m, right_x_m, right_y_m;  // planned soles
  std::vector<double> true_x_m, true_y_m;                        // torso, ground truth
};

struct EngineFigures {
  std::string engine;
  double forward_mps = 0, forward_commanded_mps = 0, backward_mps = 0, sideways_mps = 0, turn_rad_s = 0;
  double heading_drift_rad = 0, speed_ratio = 0;
  double zmp_in_support = 0, zmp_rms_mm = 0;  // NaN when the engine plans no ZMP
  double max_impulse_front_ns = 0, max_impulse_back_ns = 0, max_impulse_side_ns = 0;
  double cycle_us = 0;
  int falls = 0, runs = 0;
  WalkTrace trace;
};

// progress(text): one line per finished part.
EngineFigures run_walk_benchmark(const WalkBenchPlan& plan, const std::string& engine,
                                 const ControllerFactory& controller, const RunSettings& settings,
                                 const std::function<void(const std::string&)>& progress = {});

}  // namespace naoloop::stability_experiments
