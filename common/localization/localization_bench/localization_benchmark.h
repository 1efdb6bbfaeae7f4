// The localization benchmark: every method (localization_run.h) on the same worlds, for every seed,
// scenario (scenarios.h) and calibration condition, judged (localization_metrics.h):
//   tracking[condition]  from the walk and mirrored_start runs of that condition, frames from skip_s on;
//   kidnap               the kidnap runs of the calibrated robot (false jumps: every run);
//   side_correct         every run, both conditions (and the mirrored_start runs alone);
//   update_ms            wall time of one frame's percept conversion, predict, update and estimate
//                        (mean; this machine's, not part of any pass or fail).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "localization/localization_bench/localization_metrics.h"

namespace naoloop::localization_bench {

struct BenchmarkConfig {
  int seeds = 3;
  ScenarioDurations durations;
  WorldSettings settings;
  double skip_s = 2.0;
};

struct MethodFigures {
  std::map<Calibration, TrackingFigures> tracking;
  KidnapFigures kidnap;
  double side_correct = 0.0;
  double side_correct_mirrored_start = 0.0;           // the mirrored_start runs alone
  std::map<std::string, double> side_correct_by_run;  // "<scenario> <condition>": that run set's share
  int false_jumps_without_kidnap = 0;                 // in the walk and mirrored_start runs
  double update_ms = 0.0;
  double update_p95_ms = 0.0;
  int min_particles_seen = 0;
  int max_particles_seen = 0;
};

// Seed 1's runs of one scenario and condition, every method's, for the pictures.
struct PicturedRuns {
  std::string scenario;
  Calibration calibration = Calibration::kCalibrated;
  std::map<std::string, RunFrames> by_method;
};

struct BenchmarkResult {
  BenchmarkConfig config;
  std::vector<std::string> methods;  // in order
  std::map<std::string, MethodFigures> figures;
  std::vector<PicturedRuns> pictured;
  double run_time_s = 0.0;
};

BenchmarkResult run_localization_benchmark(const BenchmarkConfig& config, const field::FieldModel& field,
                                           const kinematics::NaoModel& nao,
                                           const std::map<std::string, camera::CameraIntrinsics>& cameras);

// {"methods": {name: {"calibrated": T, "pitch_error_1deg": T, "kidnap": K, "side_correct", "update_ms",
// ...}}, "config": ..., "targets": ..., "notes": ...}.
nlohmann::json benchmark_json(const BenchmarkResult& result);
// The figures beside the targets, and which targets are not reached.
void print_benchmark(std::ostream& out, const BenchmarkResult& result);

}  // namespace naoloop::localization_bench
