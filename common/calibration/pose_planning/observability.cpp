#include "calibration/pose_planning/observability.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace naoloop::pose_planning {
namespace {

using calibration::kNumParams;

// The parameters that are offsets of measured joints: the derivative of every residual with respect
// to the measured angle equals the one with respect to its offset (the model sees q + dq).
constexpr std::array<int, 13> kMeasuredJointParams = {
    calibration::kHipYawPitch, calibration::kLHipRoll,    calibration::kLHipPitch,  calibration::kLKneePitch,
    calibration::kLAnklePitch, calibration::kLAnkleRoll,  calibration::kRHipRoll,   calibration::kRHipPitch,
    calibration::kRKneePitch,  calibration::kRAnklePitch, calibration::kRAnkleRoll, calibration::kHeadYaw,
    calibration::kHeadPitch};

std::string sample_of(const std::string& row_label) { return row_label.substr(0, row_label.find('/')); }

}  // namespace

Formulation formulation_from_name(const std::string& name) {
  if (name == "closed-loop") return Formulation::kClosedLoop;
  if (name == "left-leg") return Formulation::kLeftLegOnly;
  throw std::invalid_argument("unknown formulation '" + name + "' (closed-loop | left-leg)");
}

const char* name_of(Formulation formulation) {
  return formulation == Formulation::kClosedLoop ? "closed-loop" : "left-leg";
}

calibration::CalibrationSettings with_formulation(calibration::CalibrationSettings settings,
                                                  Formulation formulation) {
  if (formulation == Formulation::kLeftLegOnly) settings.closed_loop_residual = false;
  return settings;
}

std::vector<int> enabled_params(const calibration::ParamMask& enabled) {
  std::vector<int> out;
  for (int i = 0; i < kNumParams; ++i) {
    if (enabled[i]) out.push_back(i);
  }
  return out;
}

std::vector<calibration::SyntheticPose> synthetic_poses(const std::vector<CalibrationPose>& poses) {
  std::vector<calibration::SyntheticPose> out;
  for (const CalibrationPose& p : poses) {
    calibration::SyntheticPose s;
    s.camera = p.camera;
    s.stance = p.stance;
    out.push_back(s);
  }
  return out;
}

calibration::SampleSet nominal_samples(const calibration::CalibrationSetup& setup,
                                       const calibration::CalibrationSettings& settings,
                                       const std::vector<CalibrationPose>& poses,
                                       const calibration::ParamVector& offsets) {
  calibration::SyntheticOptions options;
  options.hidden_offsets_rad = offsets;
  options.check_joint_limits = false;
  options.min_corners = 0;
  options.robot_id = "nominal";
  calibration::SampleSet set =
      calibration::make_synthetic_samples(setup, settings.feet, synthetic_poses(poses), options);
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const int corners = static_cast<int>(set.samples[i].corners.size());
    if (corners < settings.min_corners_per_sample) {
      throw std::invalid_argument("pose " + std::to_string(i) + ": the " + poses[i].camera + " camera sees " +
                                  std::to_string(corners) + " marker corners, at least " +
                                  std::to_string(settings.min_corners_per_sample) + " needed");
    }
  }
  return set;
}

Eigen::MatrixXd whitened_jacobian(const calibration::ResidualJacobian& jacobian,
                                  const std::vector<int>& params, double joint_noise_rad,
                                  Eigen::VectorXd* residuals) {
  const Eigen::MatrixXd& full = jacobian.jacobian;
  Eigen::MatrixXd out(full.rows(), static_cast<Eigen::Index>(params.size()));
  for (std::size_t k = 0; k < params.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = full.col(params[k]);
  if (residuals) *residuals = jacobian.residuals;
  if (!(joint_noise_rad > 0)) return out;
  // Rows of one sample are contiguous (residual_jacobian adds them sample by sample).
  Eigen::Index begin = 0;
  while (begin < full.rows()) {
    const std::string sample = sample_of(jacobian.row_labels[static_cast<std::size_t>(begin)]);
    Eigen::Index end = begin;
    while (end < full.rows() && sample_of(jacobian.row_labels[static_cast<std::size_t>(end)]) == sample)
      ++end;
    const Eigen::Index rows = end - begin;
    Eigen::MatrixXd jq(rows, static_cast<Eigen::Index>(kMeasuredJointParams.size()));
    for (std::size_t k = 0; k < kMeasuredJointParams.size(); ++k) {
      jq.col(static_cast<Eigen::Index>(k)) = full.block(begin, kMeasuredJointParams[k], rows, 1);
    }
    const Eigen::MatrixXd cov =
        Eigen::MatrixXd::Identity(rows, rows) + joint_noise_rad * joint_noise_rad * jq * jq.transpose();
    const Eigen::LLT<Eigen::MatrixXd> llt(cov);
    out.middleRows(begin, rows) = llt.matrixL().solve(out.middleRows(begin, rows));
    if (residuals) residuals->segment(begin, rows) = llt.matrixL().solve(residuals->segment(begin, rows));
    begin = end;
  }
  return out;
}

Direction describe_direction(const Eigen::VectorXd& vector, const std::vector<int>& params) {
  Direction d;
  const double largest = vector.cwiseAbs().maxCoeff();
  if (!(largest > 0)) return d;
  Eigen::VectorXd v = vector / largest;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::abs(v(i)) >= 0.005) {
      if (v(i) < 0 && d.terms.empty()) v = -v;  // the first term positive
      d.terms.push_back({params[static_cast<std::size_t>(i)], v(i)});
    }
  }
  std::ostringstream text;
  for (std::size_t k = 0; k < d.terms.size(); ++k) {
    const double c = d.terms[k].coefficient;
    if (k > 0) text << (c < 0 ? " - " : " + ");
    if (k == 0 && c < 0) text << "-";
    if (std::abs(std::abs(c) - 1.0) > 0.005) text << std::fixed << std::setprecision(2) << std::abs(c) << " ";
    text << calibration::kParamNames[d.terms[k].param];
  }
  d.text = text.str();
  return d;
}

ObservabilityReport analyse_jacobian(const Eigen::MatrixXd& jacobian, const std::vector<int>& params,
                                     int poses, double rank_tolerance) {
  if (jacobian.cols() != static_cast<Eigen::Index>(params.size())) {
    throw std::invalid_argument("analyse_jacobian: one column per parameter expected");
  }
  ObservabilityReport r;
  r.params = params;
  r.poses = poses;
  r.residuals = static_cast<int>(jacobian.rows());
  r.rank_tolerance = rank_tolerance;
  const int n = static_cast<int>(params.size());
  if (n == 0) return r;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  // JacobiSVD gives min(rows, cols) values; a tall-enough Jacobian is the normal case, pad otherwise.
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
  s.head(svd.singularValues().size()) = svd.singularValues();
  const Eigen::MatrixXd& v = svd.matrixV();
  r.singular_values = s;
  const double s1 = s(0);
  r.rank = 0;
  for (int i = 0; i < n; ++i) r.rank += s(i) > rank_tolerance * s1 ? 1 : 0;
  const double sl = s(n - 1);
  const bool full = r.rank == n;
  const double inf = std::numeric_limits<double>::infinity();
  r.condition_number = full ? s1 / sl : inf;
  double log_sum = 0, inverse_sum = 0;
  for (int i = 0; i < n; ++i) {
    log_sum += std::log(s(i));
    inverse_sum += 1.0 / s(i);
  }
  r.o1 = full ? std::exp(log_sum / n) / std::sqrt(std::max(1, poses)) : 0.0;
  r.o2 = full ? sl / s1 : 0.0;
  r.o3 = full ? sl : 0.0;
  r.o4 = full && s1 > 0 ? sl * sl / s1 : 0.0;
  r.o5 = full ? 1.0 / inverse_sum : 0.0;
  r.log_det = full ? 2.0 * log_sum : -inf;
  r.weakest = describe_direction(v.col(n - 1), params);
  r.bound_rad.assign(static_cast<std::size_t>(n), inf);
  if (full) {
    r.covariance_rad2 = v * s.cwiseInverse().cwiseAbs2().asDiagonal() * v.transpose();
    for (int i = 0; i < n; ++i) {
      double variance = 0;
      for (int k = 0; k < n; ++k) variance += v(i, k) * v(i, k) / (s(k) * s(k));
      r.bound_rad[static_cast<std::size_t>(i)] = std::sqrt(variance);
    }
    return r;
  }
  // Null space in reduced row echelon form: pivots in parameter order.
  const int k = n - r.rank;
  Eigen::MatrixXd basis = v.rightCols(k).transpose();  // k x n, orthonormal rows
  int row = 0;
  for (int col = 0; col < n && row < k; ++col) {
    Eigen::Index best = row;
    basis.col(col).segment(row, k - row).cwiseAbs().maxCoeff(&best);
    best += row;
    if (std::abs(basis(best, col)) < 1e-6) continue;
    basis.row(row).swap(basis.row(best));
    basis.row(row) /= basis(row, col);
    for (int other = 0; other < k; ++other) {
      if (other != row) basis.row(other) -= basis(other, col) * basis.row(row);
    }
    ++row;
  }
  for (int i = 0; i < k; ++i) r.unobservable.push_back(describe_direction(basis.row(i).transpose(), params));
  return r;
}

ObservabilityReport observe_poses(const calibration::CalibrationSetup& setup,
                                  const calibration::CalibrationSettings& base,
                                  const std::vector<CalibrationPose>& poses, const ObserveOptions& options) {
  const calibration::CalibrationSettings settings = with_formulation(base, options.formulation);
  const calibration::SampleSet samples = nominal_samples(setup, settings, poses);
  const calibration::ResidualJacobian jacobian =
      calibration::residual_jacobian(setup, samples, settings, calibration::ParamVector{});
  const std::vector<int> params = enabled_params(settings.enabled);
  return analyse_jacobian(whitened_jacobian(jacobian, params, options.joint_noise_rad), params,
                          static_cast<int>(poses.size()), options.rank_tolerance);
}

}  // namespace naoloop::pose_planning
