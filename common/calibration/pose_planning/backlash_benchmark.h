// Accuracy of the joint estimate of offsets and backlash (calibration/backlash_solve.h) against
// its Cramer-Rao bound, Monte Carlo.
//
// Each trial draws hidden offsets uniformly in +-init_error (enabled parameters) and a play per joint
// b_j = backlash * (1 + spread * u), u uniform in [-1, 1]; the poses are the plan from below plus the
// planner's revisits from above (backlash_planner.h). A sample of pose i approached with a reads
//   q = theta - (dq - b * side_i(a))     (side: calibration/backlash.h at the pose's nominal torso)
// plus corner, encoder and inertial noise (synthetic.h). calibrate_with_backlash() then estimates the
// published offsets (the working stance's state: dq - b * side(working)) and the plays. The bound
// per trial is F^-1 of backlash_information() at the truth (published offsets: A F^-1 A^T); the
// reported bound is the RMS over trials, the error the RMS over trials. Deterministic per seed.
#pragma once

#include <string>
#include <vector>

#include "calibration/core/backlash.h"
#include "calibration/pose_planning/pose_file.h"
#include "platform/util/angles.h"

namespace naoloop::pose_planning {

struct BacklashBenchmarkOptions {
  int trials = 20;
  unsigned seed = 1;
  double noise_px = 0.5;
  double init_error_rad = util::deg_to_rad(3.0);
  double joint_noise_rad = util::deg_to_rad(0.025);
  double inertial_noise_rad = util::deg_to_rad(0.09);
  double backlash_rad = util::deg_to_rad(0.15);
  double spread = 0.6;
  int extra_poses = 6;  // revisits (0: every pose)
};

struct BacklashBenchmarkResult {
  BacklashBenchmarkOptions options;
  int poses = 0, revisits = 0, trials_used = 0;
  std::vector<int> params;  // enabled parameters (published offsets)
  std::vector<double> offset_rms_rad, offset_bound_rad;
  calibration::BacklashMask observable{};  // of the plan (as the solver decides it, first trial)
  calibration::BacklashVector play_rms_rad{}, play_bound_rad{};
  double offset_efficiency = 0.0, play_efficiency = 0.0;  // max rms / bound
  std::vector<double> ground_rms_m;                       // top camera, working state, 1 m and 3 m
  double mean_solve_ms = 0.0;
};

BacklashBenchmarkResult run_backlash_benchmark(const calibration::CalibrationSetup& setup,
                                               const calibration::CalibrationSettings& settings,
                                               const calibration::BacklashSettings& backlash,
                                               const std::vector<CalibrationPose>& poses,
                                               const BacklashBenchmarkOptions& options);

}  // namespace naoloop::pose_planning
