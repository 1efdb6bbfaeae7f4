#include "calibration/pose_planning/backlash_planner.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "calibration/core/calibrator.h"
#include "calibration/pose_planning/observability.h"
#include "platform/util/angles.h"

namespace naoloop::pose_planning {
namespace {

using calibration::BacklashVector;
using calibration::kBacklashJointParams;
using calibration::kNumBacklashJoints;

constexpr double kPriorStdRad = 3.14159265358979323846 / 180.0;  // 1 deg, only to rank revisits

// One pose's whitened rows (enabled parameter columns, then the 13 joint columns for the plays).
struct PoseRows {
  Eigen::MatrixXd params;  // W J over the enabled parameters
  Eigen::MatrixXd joints;  // W J over the 13 joint offsets
  BacklashVector below{}, above{};
};

Eigen::MatrixXd rows_of(const PoseRows& p, const BacklashVector& sides) {
  Eigen::MatrixXd out(p.params.rows(), p.params.cols() + kNumBacklashJoints);
  out.leftCols(p.params.cols()) = p.params;
  for (int k = 0; k < kNumBacklashJoints; ++k) out.col(p.params.cols() + k) = -sides[k] * p.joints.col(k);
  return out;
}

// Variances of the plays from information `f` (parameters first); `prior`: add the weak prior.
BacklashVector play_variances(Eigen::MatrixXd f, int n, bool prior) {
  if (prior) {
    for (int k = 0; k < kNumBacklashJoints; ++k) f(n + k, n + k) += 1.0 / (kPriorStdRad * kPriorStdRad);
  }
  BacklashVector out{};
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(f);
  if (!lu.isInvertible()) {
    out.fill(std::numeric_limits<double>::infinity());
    return out;
  }
  const Eigen::MatrixXd c = lu.inverse();
  for (int k = 0; k < kNumBacklashJoints; ++k) out[k] = c(n + k, n + k);
  return out;
}

std::vector<PoseRows> pose_rows(const calibration::CalibrationSetup& setup,
                                const calibration::CalibrationSettings& settings,
                                const calibration::BacklashSettings& backlash,
                                const std::vector<CalibrationPose>& poses,
                                const calibration::ParamVector& nominal) {
  const calibration::SampleSet samples = nominal_samples(setup, settings, poses, nominal);
  const calibration::ResidualJacobian rj = calibration::residual_jacobian(setup, samples, settings, nominal);
  std::vector<int> all(calibration::kNumParams);
  for (int k = 0; k < calibration::kNumParams; ++k) all[k] = k;
  const Eigen::MatrixXd wj = whitened_jacobian(rj, all, settings.joint_sigma_rad);
  const std::vector<int> params = enabled_params(settings.enabled);
  const int n = static_cast<int>(params.size());
  const calibration::MeasurementModel model(setup.model, settings.feet);

  std::vector<PoseRows> rows;
  Eigen::Index begin = 0;
  for (std::size_t i = 0; i < samples.samples.size(); ++i) {
    const std::string prefix = samples.samples[i].id + "/";
    Eigen::Index end = begin;
    while (end < wj.rows() && rj.row_labels[static_cast<std::size_t>(end)].rfind(prefix, 0) == 0) ++end;
    PoseRows p;
    p.params.resize(end - begin, n);
    for (int k = 0; k < n; ++k) p.params.col(k) = wj.block(begin, params[k], end - begin, 1);
    p.joints.resize(end - begin, kNumBacklashJoints);
    for (int k = 0; k < kNumBacklashJoints; ++k)
      p.joints.col(k) = wj.block(begin, kBacklashJointParams[k], end - begin, 1);
    const calibration::SampleKinematics joints = calibration::sample_kinematics(samples.samples[i], "plan");
    p.below = calibration::sample_sides(model, joints, +1, nominal, backlash);
    p.above = calibration::sample_sides(model, joints, -1, nominal, backlash);
    rows.push_back(std::move(p));
    begin = end;
  }

  return rows;
}

}  // namespace

BacklashPlan plan_backlash_revisits(const calibration::CalibrationSetup& setup,
                                    const calibration::CalibrationSettings& settings,
                                    const calibration::BacklashSettings& backlash,
                                    const std::vector<CalibrationPose>& poses, int extra) {
  const std::vector<int> params = enabled_params(settings.enabled);
  const int n = static_cast<int>(params.size());
  const std::vector<PoseRows> rows = pose_rows(setup, settings, backlash, poses, {});
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n + kNumBacklashJoints, n + kNumBacklashJoints);
  std::vector<BacklashVector> sides;
  for (const PoseRows& p : rows) {
    const Eigen::MatrixXd r = rows_of(p, p.below);
    f += r.transpose() * r;
    sides.push_back(p.below);
  }
  BacklashPlan plan;
  const int wanted =
      extra <= 0 ? static_cast<int>(rows.size()) : std::min<int>(extra, static_cast<int>(rows.size()));
  std::vector<bool> used(rows.size(), false);
  auto observable_count = [&](const Eigen::MatrixXd& info, const std::vector<BacklashVector>& s,
                              calibration::BacklashMask* mask, BacklashVector* bound) {
    const calibration::BacklashMask spread = calibration::observable_backlash(s, backlash);
    // Plays without spread carry no information of their own: held out of the bound (exactly zero columns).
    std::vector<int> keep(params.size());
    for (int k = 0; k < n; ++k) keep[k] = k;
    for (int k = 0; k < kNumBacklashJoints; ++k)
      if (spread[k]) keep.push_back(n + k);
    Eigen::MatrixXd sub(keep.size(), keep.size());
    for (std::size_t a = 0; a < keep.size(); ++a)
      for (std::size_t b = 0; b < keep.size(); ++b) sub(a, b) = info(keep[a], keep[b]);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(sub);
    int count = 0;
    BacklashVector bounds{};
    bounds.fill(std::nan(""));
    calibration::BacklashMask m{};
    if (lu.isInvertible()) {
      const Eigen::MatrixXd c = lu.inverse();
      for (std::size_t a = n; a < keep.size(); ++a) {
        const int k = keep[a] - n;
        bounds[k] = std::sqrt(c(a, a));
        m[k] = bounds[k] < backlash.wear_threshold_rad / 3.0;
        count += m[k];
      }
    }
    if (mask) *mask = m;
    if (bound) *bound = bounds;
    return count;
  };
  for (int step = 0; step < wanted; ++step) {
    int best = -1;
    double best_trace = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (used[i]) continue;
      const Eigen::MatrixXd r = rows_of(rows[i], rows[i].above);
      const BacklashVector v = play_variances(f + r.transpose() * r, n, true);
      double trace = 0;
      for (double x : v) trace += x;
      if (trace < best_trace) {
        best_trace = trace;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) break;
    used[best] = true;
    const Eigen::MatrixXd r = rows_of(rows[best], rows[best].above);
    f += r.transpose() * r;
    sides.push_back(rows[best].above);
    plan.revisits.push_back(best);
    plan.observable_after.push_back(observable_count(f, sides, nullptr, nullptr));
  }
  observable_count(f, sides, &plan.observable, &plan.bound_rad);
  return plan;
}

Eigen::MatrixXd backlash_information(const calibration::CalibrationSetup& setup,
                                     const calibration::CalibrationSettings& settings,
                                     const calibration::BacklashSettings& backlash,
                                     const std::vector<CalibrationPose>& poses,
                                     const std::vector<int>& revisits, const calibration::ParamVector& at) {
  const std::vector<PoseRows> rows = pose_rows(setup, settings, backlash, poses, at);
  const int n = static_cast<int>(enabled_params(settings.enabled).size());
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n + kNumBacklashJoints, n + kNumBacklashJoints);
  for (const PoseRows& p : rows) {
    const Eigen::MatrixXd r = rows_of(p, p.below);
    f += r.transpose() * r;
  }
  for (int i : revisits) {
    const Eigen::MatrixXd r =
        rows_of(rows[static_cast<std::size_t>(i)], rows[static_cast<std::size_t>(i)].above);
    f += r.transpose() * r;
  }
  return f;
}

std::vector<PlannedPose> with_backlash_revisits(const std::vector<PlannedPose>& plan,
                                                const BacklashPlan& revisits) {
  std::vector<PlannedPose> out = plan;
  for (int i : revisits.revisits) {
    PlannedPose p = plan[static_cast<std::size_t>(i)];
    p.approach_sign = -1;
    out.push_back(p);
  }
  return out;
}

}  // namespace naoloop::pose_planning
