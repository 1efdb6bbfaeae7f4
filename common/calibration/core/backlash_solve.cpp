#include "calibration/core/backlash_solve.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "calibration/core/closed_loop_error.h"
#include "calibration/core/corner_cost_factory.h"
#include "calibration/core/ground_plane_error.h"
#include "calibration/core/inertial_error.h"
#include "calibration/core/reprojection_error.h"
#include "calibration/core/sample_checks.h"
#include "calibration/core/stage_report.h"
#include "calibration/core/task_accuracy.h"
#include "platform/util/angles.h"
#include "platform/util/format.h"

namespace naoloop::calibration {
namespace {

constexpr int kRounds = 2;  // whitening at calibrate()'s estimate, then once at the new one
constexpr double kCovarianceMinReciprocalCondition = 1e-14;
const std::vector<double> kTaskDistancesM = {1.0, 3.0};

using RowJacobian = Eigen::Matrix<double, Eigen::Dynamic, kNumParams, Eigen::RowMajor>;

std::string fmt(double value, int precision = 3) { return util::format_fixed(value, precision); }

// One sample's residual functors (owned) and its contact sides.
struct BacklashSample {
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  int rows = 0;
  BacklashVector sides{};
  SampleKinematics joints;
  camera::CameraIntrinsics intrinsics;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector2d>> corners;  // in the feet frame, detected px

  // Stacked residuals and Jacobian by the parameters at effective offsets p.
  bool evaluate(const double* p, Eigen::VectorXd& r, RowJacobian* j) const {
    r.resize(rows);
    if (j) j->resize(rows, kNumParams);
    const double* params[1] = {p};
    int row = 0;
    for (const auto& c : costs) {
      double* jac[1] = {j ? j->data() + row * kNumParams : nullptr};
      if (!c->Evaluate(params, r.data() + row, j ? jac : nullptr)) return false;
      row += c->num_residuals();
    }
    return true;
  }
  ParamVector effective(const double* x, const double* b) const {
    ParamVector p{};
    std::copy(x, x + kNumParams, p.begin());
    apply_backlash(sides, b, p.data());
    return p;
  }
};

class BacklashSampleCost final : public ceres::CostFunction {
 public:
  BacklashSampleCost(const BacklashSample& sample, Eigen::MatrixXd whitening)
      : sample_(sample), whitening_(std::move(whitening)) {
    set_num_residuals(sample_.rows);
    mutable_parameter_block_sizes()->push_back(kNumParams);
    mutable_parameter_block_sizes()->push_back(kNumBacklashJoints);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const ParamVector p = sample_.effective(parameters[0], parameters[1]);
    const bool want = jacobians && (jacobians[0] || jacobians[1]);
    Eigen::VectorXd r;
    RowJacobian j;
    if (!sample_.evaluate(p.data(), r, want ? &j : nullptr)) return false;
    const int m = sample_.rows;
    Eigen::Map<Eigen::VectorXd>(residuals, m) = whitening_ * r;
    if (!want) return true;
    const RowJacobian wj = whitening_ * j;
    if (jacobians[0]) Eigen::Map<RowJacobian>(jacobians[0], m, kNumParams) = wj;
    if (jacobians[1]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, kNumBacklashJoints, Eigen::RowMajor>> jb(
          jacobians[1], m, kNumBacklashJoints);
      for (int k = 0; k < kNumBacklashJoints; ++k)
        jb.col(k) = -sample_.sides[k] * wj.col(kBacklashJointParams[k]);
    }
    return true;
  }

 private:
  const BacklashSample& sample_;
  Eigen::MatrixXd whitening_;
};

// W = L^-1 for S = I + sigma_q^2 J_q J_q^T at the sample's effective offsets (calibrator.cpp).
Eigen::MatrixXd whitening(const BacklashSample& s, const ParamVector& x, const BacklashVector& b,
                          double sigma_q) {
  const int m = s.rows;
  if (sigma_q <= 0) return Eigen::MatrixXd::Identity(m, m);
  const ParamVector p = s.effective(x.data(), b.data());
  Eigen::VectorXd r;
  RowJacobian j;
  if (!s.evaluate(p.data(), r, &j)) throw std::runtime_error("residuals cannot be evaluated at the estimate");
  Eigen::MatrixXd jq(m, kNumBacklashJoints);
  for (int k = 0; k < kNumBacklashJoints; ++k) jq.col(k) = j.col(kBacklashJointParams[k]);
  const Eigen::MatrixXd cov = Eigen::MatrixXd::Identity(m, m) + sigma_q * sigma_q * jq * jq.transpose();
  return Eigen::LLT<Eigen::MatrixXd>(cov).matrixL().solve(Eigen::MatrixXd::Identity(m, m));
}

std::vector<BacklashSample> prepare(const CalibrationSetup& setup, const SampleSet& set,
                                    const CalibrationSettings& settings, const MeasurementModel& model,
                                    const CalibrationResult& result, const BacklashSettings& bs) {
  std::vector<BacklashSample> out;
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const CalibrationSample& s = set.samples[i];
    BacklashSample b;
    b.joints = sample_kinematics(s, samples_source(set) + ": " + sample_label(i, s.id));
    b.joints.camera = kinematics::camera_from_name(s.camera);
    const camera::CameraIntrinsics& reference = setup.cameras.at(s.camera);
    b.intrinsics = s.image_width_px != 0 || s.image_height_px != 0
                       ? reference.scaled_to(s.image_width_px, s.image_height_px)
                       : reference;
    const CornerCostFactory corner_costs(model, b.joints, DiffMode::kAutomatic,
                                         settings.numeric_relative_step);
    for (const CornerObservation& c : s.corners) {
      const Eigen::Vector3d corner = setup.board.corner_in_feet(c.id);
      b.corners.emplace_back(corner, c.uv_px);
      b.costs.emplace_back(settings.corner_residual == CornerResidual::kImage
                               ? corner_costs.image(b.intrinsics, corner, c.uv_px, settings.corner_sigma_px)
                               : corner_costs.ground(b.intrinsics.undistort_to_normalized(c.uv_px), corner,
                                                     settings.ground_sigma_m));
      b.rows += 2;
    }
    if (settings.closed_loop_residual) {
      b.costs.emplace_back(ClosedLoopError::Create(DiffMode::kAutomatic, settings.numeric_relative_step,
                                                   model, b.joints, settings.loop_position_sigma_m,
                                                   settings.loop_rotation_sigma_rad));
      b.rows += 6;
    }
    if (settings.inertial_residual && s.inertial && (result.enabled[kImuRoll] || result.enabled[kImuPitch])) {
      b.costs.emplace_back(InertialError::Create(DiffMode::kAutomatic, settings.numeric_relative_step, model,
                                                 b.joints, s.inertial->roll_rad, s.inertial->pitch_rad,
                                                 settings.inertial_sigma_rad));
      b.rows += 2;
    }
    b.sides = sample_sides(model, b.joints, s.approach_sign, result.estimate_rad, bs);
    out.push_back(std::move(b));
  }
  return out;
}

void hold_constant(ceres::Problem& problem, double* block, int size, const std::vector<int>& constant) {
  if (static_cast<int>(constant.size()) == size) {
    problem.SetParameterBlockConstant(block);
  } else if (!constant.empty()) {
    problem.SetManifold(block, new ceres::SubsetManifold(size, constant));
  }
}

struct Problem {
  ceres::Problem problem;
  int rows = 0;
};

void build(Problem& out, std::vector<BacklashSample>& samples, const std::vector<Eigen::MatrixXd>& w,
           ParamVector& x, BacklashVector& b, const ParamMask& enabled, const BacklashMask& free_b) {
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out.problem.AddResidualBlock(new BacklashSampleCost(samples[i], w[i]), nullptr, x.data(), b.data());
    out.rows += samples[i].rows;
  }
  std::vector<int> cx, cb;
  for (int k = 0; k < kNumParams; ++k)
    if (!enabled[k]) cx.push_back(k);
  for (int k = 0; k < kNumBacklashJoints; ++k)
    if (!free_b[k]) cb.push_back(k);
  hold_constant(out.problem, x.data(), kNumParams, cx);
  hold_constant(out.problem, b.data(), kNumBacklashJoints, cb);
}

// The GLS solves' options: calibrate()'s tolerances.
ceres::Solver::Options gls_options(const CalibrationSettings& settings) {
  ceres::Solver::Options options;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = settings.max_iterations;
  options.function_tolerance = settings.function_tolerance;
  options.gradient_tolerance = settings.gradient_tolerance;
  options.parameter_tolerance = settings.parameter_tolerance;
  options.logging_type = ceres::SILENT;
  return options;
}

// Covariance of (x, b) at the solution, scaled by max(1, sqrt(reduced chi2)).
struct JointCovariance {
  std::vector<int> xp, bp;  // the estimated parameters, then the observable joints: the matrix's order
  Eigen::MatrixXd c;        // (n + nb) x (n + nb), n = xp.size(), nb = bp.size()
  bool ok = false;
};

// The fit's size, cost and reduced chi2 go to `result` with the scale.
JointCovariance joint_covariance(std::vector<BacklashSample>& samples, const ParamVector& x,
                                 const BacklashVector& b, const CalibrationSettings& settings,
                                 const BacklashMask& observable, int nb, CalibrationResult& result) {
  std::vector<Eigen::MatrixXd> w;
  for (const BacklashSample& s : samples) w.push_back(whitening(s, x, b, settings.joint_sigma_rad));
  Problem p;
  ParamVector xc = x;
  BacklashVector bc = b;
  build(p, samples, w, xc, bc, result.enabled, observable);
  double cost = 0;
  p.problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  JointCovariance out;
  std::vector<int>& xp = out.xp;
  std::vector<int>& bp = out.bp;
  for (int k = 0; k < kNumParams; ++k)
    if (result.enabled[k]) xp.push_back(k);
  for (int k = 0; k < kNumBacklashJoints; ++k)
    if (observable[k]) bp.push_back(k);
  const int n = static_cast<int>(xp.size());
  result.residuals = p.rows;
  result.free_parameters = n + nb;
  result.final_cost = cost;
  const int dof = p.rows - n - nb;
  result.reduced_chi2 = dof > 0 ? 2.0 * cost / dof : std::nan("");
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.null_space_rank = 0;
  cov_options.min_reciprocal_condition_number = kCovarianceMinReciprocalCondition;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {
      {xc.data(), xc.data()}, {xc.data(), bc.data()}, {bc.data(), bc.data()}};
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n + nb, n + nb);
  bool ok = covariance.Compute(blocks, &p.problem);
  if (ok) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cxx(n, n), cxb(n, nb), cbb(nb, nb);
    ok = covariance.GetCovarianceBlockInTangentSpace(xc.data(), xc.data(), cxx.data()) &&
         covariance.GetCovarianceBlockInTangentSpace(xc.data(), bc.data(), cxb.data()) &&
         covariance.GetCovarianceBlockInTangentSpace(bc.data(), bc.data(), cbb.data());
    c.topLeftCorner(n, n) = cxx;
    c.topRightCorner(n, nb) = cxb;
    c.bottomLeftCorner(nb, n) = cxb.transpose();
    c.bottomRightCorner(nb, nb) = cbb;
  }
  result.std_scale = std::isfinite(result.reduced_chi2) ? std::max(1.0, std::sqrt(result.reduced_chi2)) : 1.0;
  c *= result.std_scale * result.std_scale;
  out.c = c;
  out.ok = ok;
  return out;
}

// The working stance's state: upright, the head pitched at the 1 m point. The offsets published for
// it (x with the play applied) and their covariance A C A^T into `result`; the play into `report`.
void publish_working_state(const CalibrationSetup& setup, const CalibrationSettings& settings,
                           const BacklashSettings& bs, const ParamVector& x, const BacklashVector& b,
                           const JointCovariance& cov, BacklashReport& report, CalibrationResult& result) {
  const std::vector<int>& xp = cov.xp;
  const std::vector<int>& bp = cov.bp;
  const int n = static_cast<int>(xp.size()), nb = static_cast<int>(bp.size());
  const TaskSensitivity sensitivity =
      task_sensitivity(setup, settings.feet, kinematics::CameraId::kTop, x, kTaskDistancesM);
  const double head_pitch = sensitivity.head_pitch_rad.empty() ? 0.0 : sensitivity.head_pitch_rad[0];
  report.working_side = working_sides(+1, 0.0, 0.0, head_pitch, bs);
  report.opposite_side = working_sides(-1, 0.0, 0.0, head_pitch, bs);
  ParamVector published = x;
  apply_backlash(report.working_side, b.data(), published.data());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n + nb);
  a.leftCols(n).setIdentity();
  for (int kb = 0; kb < nb; ++kb) {
    const int param = kBacklashJointParams[bp[kb]];
    const auto row = std::find(xp.begin(), xp.end(), param);
    if (row != xp.end()) a(row - xp.begin(), n + kb) = -report.working_side[bp[kb]];
  }
  result.estimate_rad = published;
  result.std_rad.fill(std::nan(""));
  result.covariance_ok = cov.ok;
  if (cov.ok) {
    result.covariance_rad2 = a * cov.c * a.transpose();
    result.covariance_params = xp;
    for (int k = 0; k < n; ++k) result.std_rad[xp[k]] = std::sqrt(result.covariance_rad2(k, k));
  }
  report.std_rad.fill(std::nan(""));
  for (int kb = 0; kb < nb; ++kb) {
    report.value_rad[bp[kb]] = b[bp[kb]];
    if (cov.ok) report.std_rad[bp[kb]] = std::sqrt(cov.c(n + kb, n + kb));
  }
}

// Task figures in the working state (at the published offsets); the ground shift in the opposite
// state.
void task_figures(const CalibrationSetup& setup, const CalibrationSettings& settings, const BacklashVector& b,
                  bool covariance_ok, BacklashReport& report, CalibrationResult& result) {
  const TaskSensitivity sensitivity = task_sensitivity(setup, settings.feet, kinematics::CameraId::kTop,
                                                       result.estimate_rad, kTaskDistancesM);
  if (covariance_ok) {
    const TaskFigures bounds = task_bounds(sensitivity, result.covariance_rad2, result.covariance_params);
    result.task_std.available = true;
    result.task_std.ground_1m_m = bounds.ground_m[0];
    result.task_std.ground_3m_m = bounds.ground_m[1];
    result.task_std.torso_roll_rad = bounds.torso_roll_rad;
    result.task_std.torso_pitch_rad = bounds.torso_pitch_rad;
  }
  Eigen::Matrix<double, kNumParams, 1> flip = Eigen::Matrix<double, kNumParams, 1>::Zero();
  for (int k = 0; k < kNumBacklashJoints; ++k)
    flip(kBacklashJointParams[k]) = b[k] * (report.opposite_side[k] - report.working_side[k]);
  report.distances_m = kTaskDistancesM;
  for (std::size_t d = 0; d < sensitivity.ground.size(); ++d)
    report.opposite_shift_m.push_back((sensitivity.ground[d] * flip).norm());
}

// Fit statistics at the new estimate (each sample at its effective offsets).
void fit_statistics(const std::vector<BacklashSample>& samples, const MeasurementModel& model,
                    const ParamVector& x, const BacklashVector& b, CalibrationResult& result) {
  double sum_px2 = 0, max_px = 0;
  int corners = 0;
  for (const BacklashSample& s : samples) {
    const ParamVector pe = s.effective(x.data(), b.data());
    for (const auto& [corner, uv] : s.corners) {
      const ReprojectionError e(model, s.joints, s.intrinsics, corner, uv, 1.0);
      double r[2];
      if (!e(pe.data(), r)) continue;
      const double e2 = r[0] * r[0] + r[1] * r[1];
      sum_px2 += e2;
      max_px = std::max(max_px, std::sqrt(e2));
      ++corners;
    }
  }
  if (corners > 0) {
    result.rms_px = std::sqrt(sum_px2 / corners);
    result.max_px = max_px;
  }
}

// Joints whose play is above the wear threshold by 2 standard deviations reject the calibration
// ("worn: replace"); the ones above it by less get a note.
void judge_wear(const std::vector<int>& bp, const BacklashSettings& bs, BacklashReport& report,
                CalibrationResult& result) {
  for (int k : bp) {
    if (report.value_rad[k] <= bs.wear_threshold_rad) continue;
    if (!is_worn(report.value_rad[k], report.std_rad[k], bs.wear_threshold_rad)) {
      result.notes.push_back(std::string(kParamNames[kBacklashJointParams[k]]) + " play " +
                             fmt(util::rad_to_deg(report.value_rad[k])) + " +- " +
                             fmt(util::rad_to_deg(report.std_rad[k])) + " deg may be above " +
                             fmt(util::rad_to_deg(bs.wear_threshold_rad), 2) +
                             " deg, but not by 2 standard deviations: measure it again");
      continue;
    }
    report.worn.push_back(k);
    result.verdict.reasons.push_back("worn: " + std::string(kParamNames[kBacklashJointParams[k]]) + " play " +
                                     fmt(util::rad_to_deg(report.value_rad[k])) + " +- " +
                                     fmt(util::rad_to_deg(report.std_rad[k])) + " deg > " +
                                     fmt(util::rad_to_deg(bs.wear_threshold_rad), 2) + " deg");
  }
  result.verdict.accepted = result.verdict.reasons.empty();
}

void add_backlash_notes(const BacklashReport& report, int nb, CalibrationResult& result) {
  result.notes.push_back("backlash estimated for " + std::to_string(nb) + " joints from " +
                         std::to_string(report.samples_below) + " samples approached from below and " +
                         std::to_string(report.samples_above) +
                         " from above; offsets published for the working stance's backlash state "
                         "(config/calibration/backlash.yaml working_approach)");
  if (report.opposite_shift_m.size() == 2) {
    result.notes.push_back(
        "with every joint in the opposite backlash state the top camera's ground projection "
        "moves " +
        fmt(report.opposite_shift_m[0] * 1e3, 1) + " mm at 1 m, " + fmt(report.opposite_shift_m[1] * 1e3, 1) +
        " mm at 3 m");
  }
}

}  // namespace

void refine_with_backlash(const CalibrationSetup& setup, const SampleSet& set,
                          const CalibrationSettings& settings, const BacklashSettings& bs,
                          CalibrationResult& result) {
  if (!has_both_approaches(set)) return;
  BacklashReport report;
  for (const CalibrationSample& s : set.samples) {
    report.samples_below += s.approach_sign > 0;
    report.samples_above += s.approach_sign < 0;
  }
  if (!result.converged) {
    result.notes.push_back("backlash not estimated: the calibration did not converge");
    return;
  }
  const MeasurementModel model(setup.model, settings.feet);
  std::vector<BacklashSample> samples = prepare(setup, set, settings, model, result, bs);
  std::vector<BacklashVector> sides;
  for (const BacklashSample& s : samples) sides.push_back(s.sides);
  report.observable = observable_backlash(sides, bs);
  const int nb = static_cast<int>(std::count(report.observable.begin(), report.observable.end(), true));
  if (nb == 0) {
    result.notes.push_back("backlash not estimated: no joint's contact side differs between the samples");
    return;
  }

  ParamVector x = result.estimate_rad;
  BacklashVector b{};
  const ceres::Solver::Options options = gls_options(settings);
  std::vector<Eigen::MatrixXd> w;
  for (int round = 0; round < kRounds; ++round) {
    w.clear();
    for (const BacklashSample& s : samples) w.push_back(whitening(s, x, b, settings.joint_sigma_rad));
    Problem p;
    ParamVector xt = x;
    BacklashVector bt = b;
    build(p, samples, w, xt, bt, result.enabled, report.observable);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &p.problem, &summary);
    const StageReport stage = stage_report("backlash GLS " + std::to_string(round + 1), 0, summary);
    result.stages.push_back(stage);
    if (!stage.usable) {
      result.notes.push_back("backlash step failed (" + stage.termination +
                             "): offsets without backlash reported");
      return;
    }
    x = xt;
    b = bt;
    result.converged = summary.termination_type == ceres::CONVERGENCE;
    result.termination = stage.termination;
  }

  const JointCovariance cov = joint_covariance(samples, x, b, settings, report.observable, nb, result);
  publish_working_state(setup, settings, bs, x, b, cov, report, result);
  task_figures(setup, settings, b, cov.ok, report, result);
  fit_statistics(samples, model, x, b, result);

  report.wear_threshold_rad = bs.wear_threshold_rad;
  report.estimated = true;
  result.verdict = judge_calibration(result, settings);
  judge_wear(cov.bp, bs, report, result);
  add_backlash_notes(report, nb, result);
  result.backlash = report;
}

CalibrationResult calibrate_with_backlash(const CalibrationSetup& setup, const SampleSet& samples,
                                          const CalibrationSettings& settings, const BacklashSettings& bs) {
  CalibrationResult result = calibrate(setup, samples, settings);
  refine_with_backlash(setup, samples, settings, bs, result);
  return result;
}

}  // namespace naoloop::calibration
