// Accuracy benchmark: Monte Carlo of the whole calibration against the best possible (Cramer-Rao).
//
// Each trial draws hidden offsets uniformly in +-init_error for the enabled parameters and
// synthesises one sample per pose (calibration/synthetic.h: exact projection, no images) with
//   corner noise        N(0, noise_px^2) per pixel coordinate
//   encoder noise       N(0, joint_noise^2) per measured joint (one reading for both HipYawPitch)
//   inertial noise      N(0, inertial_noise^2) on roll and pitch
//   template tolerance  the right sole displaced from its template place per sample by
//                       N(0, template_position^2) per axis and rotated by N(0, template_rotation^2)
//                       per axis (what the closed-loop residual's sigmas describe)
//   backlash (option)   true angle = measured + offset + backlash * side, side = +1 / -1 the
//                       direction of the joint's last move across the dead band (2 * backlash):
//                       backlash_sides() of pose_planner.h, approach kFixed (each pose from its
//                       approach pose) or kDirect (from the previous pose). The reference is the
//                       working stance reached from its approach pose: the offsets to estimate are
//                       offset + backlash * side there.
// and solves it with calibrate() from zero offsets with the configured strategy, the estimator's
// sigmas set to the simulated noise (corner, inertial, template, encoder). The Fisher information at the
// truth (residual_jacobian() of the noise-free samples, rows whitened for encoder noise) gives each
// trial's bound; the reported bound is the RMS over trials, sqrt(mean of the per-trial variances),
// comparable with the RMS error. Task figures (task_accuracy.h): the top camera's ground error at
// the task distances and the torso's roll and pitch in the working stance, with their bounds.
// A trial succeeds ("reached the true minimum") when every parameter is within
// max(success_abs, success_bounds * its bound) of the truth; RMS errors, efficiency and the task
// errors are taken over the successful trials. Apart from that criterion, a trial whose final
// cost (calibration::objective) exceeds the cost at the truth certainly missed the global minimum:
// it is counted as a local minimum. Deterministic per seed (timings aside). Encoder noise makes one
// sample's residuals correlated; calibrate() whitens them (generalised least squares), which is
// what brings the estimate to the bound.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "calibration/pose_planning/pose_planner.h"
#include "platform/util/angles.h"

namespace naoloop::pose_planning {

struct BenchmarkOptions {
  int trials = 100;
  unsigned seed = 1;
  double noise_px = 0.5;
  double init_error_rad = util::deg_to_rad(6.5);
  double joint_noise_rad = util::deg_to_rad(0.025);  // 12-bit encoder quantisation: 0.088 deg / sqrt(12)
  double inertial_noise_rad = util::deg_to_rad(0.2);
  double template_position_m = 0.001;
  double template_rotation_rad = util::deg_to_rad(0.5);
  double backlash_rad = 0.0;
  Approach approach = Approach::kFixed;
  StanceOffset approach_offset;    // the pose file's, or the planner's default
  kinematics::StancePose working;  // the working stance (planner settings)
  double dead_band_rad = -1.0;     // a smaller move keeps the side; < 0: 2 * backlash
  std::vector<calibration::DiffMode> modes = {calibration::DiffMode::kAutomatic};
  std::vector<double> task_distances_m = {1.0, 3.0};
  double success_abs_rad = util::deg_to_rad(0.2);
  double success_bounds = 4.0;
};

struct ModeStatistics {
  calibration::DiffMode mode = calibration::DiffMode::kAutomatic;
  int successes = 0;
  double success_rate = 0.0;
  int local_minima = 0;  // trials whose final cost exceeds the cost at the truth: not the global minimum
  int accepted = 0;      // trials calibrate()'s verdict accepted
  std::vector<std::string> rejections;  // the verdict's first reason, per rejected trial (at most 5 kept)
  std::vector<double> rms_error_rad;    // per enabled parameter, successful trials
  double efficiency = 0.0;              // max over parameters of rms error / bound
  int efficiency_param = -1;
  double median_solve_ms = 0.0;
  double mean_solve_ms = 0.0;
  double median_iterations = 0.0;
  double mean_starts = 0.0;
  TaskFigures task_rms;                   // RMS over successful trials (torso: of the signed errors)
  std::vector<double> rms_error_all_rad;  // per enabled parameter, all trials
  TaskFigures task_rms_all;               // all trials
  std::vector<double> max_error_rad;      // worst |error| per parameter over all trials
};

struct BenchmarkResult {
  BenchmarkOptions options;
  int poses = 0;
  std::vector<int> params;
  std::vector<double> bound_rad;  // RMS over trials of the per-trial Cramer-Rao bound
  TaskFigures task_bound;         // ditto for the task figures
  std::vector<ModeStatistics> modes;
  double machine_cpus = 0;
  double total_time_s = 0.0;
};

using TrialProgress = std::function<void(int done, int total, const std::string& status)>;

// Throws std::invalid_argument for bad options or poses.
BenchmarkResult run_accuracy_benchmark(const calibration::CalibrationSetup& setup,
                                       const calibration::CalibrationSettings& settings,
                                       const std::vector<CalibrationPose>& poses,
                                       const BenchmarkOptions& options, const TrialProgress& progress = {});

// The result as JSON (the fields of the issue: success_rate, rms_error_deg, crlb_deg, efficiency,
// median_solve_ms, median_iterations, ground_error_mm, ground_bound_mm, ...).
std::string benchmark_json(const BenchmarkResult& result, const std::string& poses_file);

}  // namespace naoloop::pose_planning
