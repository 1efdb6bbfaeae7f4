#include "calibration/pose_planning/backlash_benchmark.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "calibration/core/backlash_solve.h"
#include "calibration/core/ground_projection.h"
#include "calibration/core/synthetic.h"
#include "calibration/core/task_accuracy.h"
#include "calibration/pose_planning/backlash_planner.h"
#include "calibration/pose_planning/observability.h"

namespace naoloop::pose_planning {
namespace {

using calibration::kBacklashJointParams;
using calibration::kNumBacklashJoints;

// Squared errors and bound variances summed over the trials used.
struct Sums {
  std::vector<double> offset_se, offset_var;
  calibration::BacklashVector play_se{}, play_var{};
  std::vector<double> ground_se;
};

// One synthetic sample per visit, read with the offsets of its backlash state: every pose from
// below, the revisits from above.
calibration::SampleSet simulate_visits(const calibration::CalibrationSetup& setup,
                                       const calibration::CalibrationSettings& settings,
                                       const calibration::BacklashSettings& backlash,
                                       const std::vector<CalibrationPose>& poses,
                                       const std::vector<int>& revisits, const BacklashBenchmarkOptions& o,
                                       const calibration::ParamVector& hidden,
                                       const calibration::BacklashVector& play, std::mt19937& rng) {
  calibration::SampleSet samples;
  samples.robot_id = "bench";
  auto visit = [&](std::size_t i, int sign, const std::string& id) {
    const auto& stance = poses[i].stance;
    const calibration::BacklashVector sides = calibration::contact_sides(
        sign, stance.torso_roll_rad, stance.torso_pitch_rad, stance.head_pitch_rad, backlash);
    calibration::ParamVector effective = hidden;
    calibration::apply_backlash(sides, play.data(), effective.data());
    calibration::SyntheticOptions so;
    so.hidden_offsets_rad = effective;
    so.pixel_noise_px = o.noise_px;
    so.joint_noise_rad = o.joint_noise_rad;
    so.inertial_noise_rad = o.inertial_noise_rad;
    so.seed = static_cast<unsigned>(rng());
    so.check_joint_limits = false;
    so.min_corners = 0;
    calibration::SampleSet one =
        calibration::make_synthetic_samples(setup, settings.feet, synthetic_poses({poses[i]}), so);
    for (auto& s : one.samples) {
      s.id = id;
      s.approach_sign = sign;
      samples.samples.push_back(s);
    }
  };
  for (std::size_t i = 0; i < poses.size(); ++i) visit(i, +1, "b" + std::to_string(i));
  for (int i : revisits) visit(static_cast<std::size_t>(i), -1, "a" + std::to_string(i));
  return samples;
}

// One solved trial against the truth of the published offsets and the bound (F at the truth,
// published: A F^-1 A^T), added to `sums`.
void score_trial(const calibration::CalibrationSetup& setup, const calibration::CalibrationSettings& settings,
                 const calibration::BacklashSettings& backlash, const std::vector<CalibrationPose>& poses,
                 const std::vector<int>& revisits, const std::vector<int>& params,
                 const calibration::ParamVector& hidden, const calibration::BacklashVector& play,
                 const calibration::CalibrationResult& result, Sums& sums) {
  const int n = static_cast<int>(params.size());
  calibration::ParamVector published = hidden;
  calibration::apply_backlash(result.backlash.working_side, play.data(), published.data());
  Eigen::MatrixXd f = backlash_information(setup, settings, backlash, poses, revisits, hidden);
  std::vector<int> keep;
  for (int k = 0; k < n; ++k) keep.push_back(k);
  for (int k = 0; k < kNumBacklashJoints; ++k)
    if (result.backlash.observable[k]) keep.push_back(n + k);
  Eigen::MatrixXd sub(keep.size(), keep.size());
  for (std::size_t a = 0; a < keep.size(); ++a)
    for (std::size_t b = 0; b < keep.size(); ++b) sub(a, b) = f(keep[a], keep[b]);
  const Eigen::MatrixXd c = sub.inverse();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(keep.size()));
  a.leftCols(n).setIdentity();
  for (std::size_t kb = n; kb < keep.size(); ++kb) {
    const int joint = keep[kb] - n;
    const auto row = std::find(params.begin(), params.end(), kBacklashJointParams[joint]);
    if (row != params.end())
      a(row - params.begin(), static_cast<Eigen::Index>(kb)) = -result.backlash.working_side[joint];
  }
  const Eigen::MatrixXd cp = a * c * a.transpose();
  for (int k = 0; k < n; ++k) {
    const double e = result.estimate_rad[params[k]] - published[params[k]];
    sums.offset_se[k] += e * e;
    sums.offset_var[k] += cp(k, k);
  }
  for (std::size_t kb = n; kb < keep.size(); ++kb) {
    const int joint = keep[kb] - n;
    const double e = result.backlash.value_rad[joint] - play[joint];
    sums.play_se[joint] += e * e;
    sums.play_var[joint] += c(kb, kb);
  }
  const auto ground = calibration::ground_projection_errors(setup, settings.feet, kinematics::CameraId::kTop,
                                                            published, result.estimate_rad, {1.0, 3.0});
  for (std::size_t d = 0; d < 2; ++d) sums.ground_se[d] += ground[d].error_m * ground[d].error_m;
}

}  // namespace

BacklashBenchmarkResult run_backlash_benchmark(const calibration::CalibrationSetup& setup,
                                               const calibration::CalibrationSettings& base,
                                               const calibration::BacklashSettings& backlash,
                                               const std::vector<CalibrationPose>& poses,
                                               const BacklashBenchmarkOptions& o) {
  calibration::CalibrationSettings settings = base;
  settings.corner_sigma_px = o.noise_px;
  settings.inertial_sigma_rad = o.inertial_noise_rad;
  settings.joint_sigma_rad = o.joint_noise_rad;
  BacklashBenchmarkResult r;
  r.options = o;
  r.poses = static_cast<int>(poses.size());
  const BacklashPlan plan = plan_backlash_revisits(setup, settings, backlash, poses, o.extra_poses);
  r.revisits = static_cast<int>(plan.revisits.size());
  r.params = enabled_params(settings.enabled);
  const int n = static_cast<int>(r.params.size());
  Sums sums;
  sums.offset_se.assign(n, 0.0);
  sums.offset_var.assign(n, 0.0);
  sums.ground_se.assign(2, 0.0);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double solve_ms = 0;
  bool first = true;
  for (int trial = 0; trial < o.trials; ++trial) {
    const calibration::ParamVector hidden =
        calibration::random_offsets(settings.enabled, o.init_error_rad, static_cast<unsigned>(rng()));
    calibration::BacklashVector play{};
    for (double& b : play) b = std::max(0.0, o.backlash_rad * (1.0 + o.spread * u(rng)));
    const calibration::SampleSet samples =
        simulate_visits(setup, settings, backlash, poses, plan.revisits, o, hidden, play, rng);
    const auto t0 = std::chrono::steady_clock::now();
    const calibration::CalibrationResult result =
        calibration::calibrate_with_backlash(setup, samples, settings, backlash);
    solve_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!result.backlash.estimated) continue;
    if (first) r.observable = result.backlash.observable;
    first = false;
    ++r.trials_used;
    score_trial(setup, settings, backlash, poses, plan.revisits, r.params, hidden, play, result, sums);
  }
  const double m = std::max(1, r.trials_used);
  for (int k = 0; k < n; ++k) {
    r.offset_rms_rad.push_back(std::sqrt(sums.offset_se[k] / m));
    r.offset_bound_rad.push_back(std::sqrt(sums.offset_var[k] / m));
    r.offset_efficiency = std::max(r.offset_efficiency, r.offset_rms_rad.back() / r.offset_bound_rad.back());
  }
  for (int k = 0; k < kNumBacklashJoints; ++k) {
    r.play_rms_rad[k] = std::sqrt(sums.play_se[k] / m);
    r.play_bound_rad[k] = std::sqrt(sums.play_var[k] / m);
    if (r.observable[k] && r.play_bound_rad[k] > 0)
      r.play_efficiency = std::max(r.play_efficiency, r.play_rms_rad[k] / r.play_bound_rad[k]);
  }
  for (double se : sums.ground_se) r.ground_rms_m.push_back(std::sqrt(se / m));
  r.mean_solve_ms = solve_ms / std::max(1, o.trials);
  return r;
}

}  // namespace naoloop::pose_planning
