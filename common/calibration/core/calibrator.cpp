#include "calibration/core/calibrator.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "calibration/core/closed_loop_error.h"
#include "calibration/core/corner_cost_factory.h"
#include "calibration/core/ground_plane_error.h"
#include "calibration/core/inertial_error.h"
#include "calibration/core/reprojection_error.h"
#include "calibration/core/sample_checks.h"
#include "calibration/core/stage_report.h"
#include "calibration/core/task_accuracy.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/angles.h"
#include "platform/util/format.h"
#include "platform/util/input_error.h"

namespace naoloop::calibration {
namespace {

using kinematics::CameraId;

struct PreparedCorner {
  int id = 0;
  Eigen::Vector2d detected_px{};
  Eigen::Vector3d corner_in_feet_m{};
  Eigen::Vector2d ray_normalized{};
};

struct PreparedSample {
  std::string id;
  std::string camera;
  SampleKinematics joints;
  camera::CameraIntrinsics intrinsics;
  std::vector<PreparedCorner> corners;
  std::optional<InertialAngles> inertial;
};

struct Prepared {
  std::vector<PreparedSample> samples;
  ParamMask enabled{};
  std::vector<std::string> notes;
};

std::string fmt(double value, int precision = 3) { return util::format_fixed(value, precision); }

// A sample's camera and its intrinsics at the sample's resolution.
const camera::CameraIntrinsics& known_camera(const CalibrationSetup& setup, const CalibrationSample& s,
                                             const std::string& source, const std::string& label) {
  const auto cam = setup.cameras.find(s.camera);
  if (cam == setup.cameras.end() || (s.camera != "top" && s.camera != "bottom")) {
    std::string known;
    for (const auto& [name, c] : setup.cameras) known += (known.empty() ? "" : ", ") + name;
    throw util::InputError(source, label + ": camera",
                           "unknown camera '" + s.camera + "' (known: " + known + ")");
  }
  return cam->second;
}

PreparedSample prepare_sample(const CalibrationSetup& setup, const CalibrationSample& s, std::size_t index,
                              const std::string& source, const CalibrationSettings& settings) {
  const std::string label = sample_label(index, s.id);
  PreparedSample p;
  p.id = s.id;
  p.camera = s.camera;
  const camera::CameraIntrinsics& reference = known_camera(setup, s, source, label);
  p.joints = sample_kinematics(s, source + ": " + label);
  p.joints.camera = kinematics::camera_from_name(s.camera);
  p.intrinsics = s.image_width_px != 0 || s.image_height_px != 0
                     ? reference.scaled_to(s.image_width_px, s.image_height_px)
                     : reference;
  p.inertial = s.inertial;
  const int board_corners = setup.board.num_corners();
  for (std::size_t k = 0; k < s.corners.size(); ++k) {
    const CornerObservation& c = s.corners[k];
    const std::string field = label + ": corners[" + std::to_string(k) + "]";
    if (c.id >= board_corners) {
      throw util::InputError(source, field + ".id",
                             "corner id " + std::to_string(c.id) + " not on the marker (ids 0.." +
                                 std::to_string(board_corners - 1) + ")");
    }
    check_corner_in_image(c, k, p.intrinsics.width_px, p.intrinsics.height_px, source, label);
    PreparedCorner pc;
    pc.id = c.id;
    pc.detected_px = c.uv_px;
    pc.corner_in_feet_m = setup.board.corner_in_feet(c.id);
    if (settings.corner_residual == CornerResidual::kGround) {
      try {
        pc.ray_normalized = p.intrinsics.undistort_to_normalized(c.uv_px);
      } catch (const std::invalid_argument& e) {
        throw util::InputError(source, field, e.what());
      }
    }
    p.corners.push_back(pc);
  }
  if (static_cast<int>(p.corners.size()) < settings.min_corners_per_sample) {
    throw util::InputError(source, label + ": corners",
                           std::to_string(p.corners.size()) + " corners, at least " +
                               std::to_string(settings.min_corners_per_sample) + " needed");
  }
  return p;
}

// Parameters the data cannot reach are fixed at 0, with a note: the inertial offsets without
// inertial data, a camera's corrections without samples from it.
ParamMask reachable_parameters(const std::vector<PreparedSample>& samples,
                               const CalibrationSettings& settings, std::vector<std::string>* notes) {
  ParamMask enabled = settings.enabled;
  const bool any_inertial = std::any_of(samples.begin(), samples.end(),
                                        [](const PreparedSample& p) { return p.inertial.has_value(); });
  if (!settings.inertial_residual || !any_inertial) {
    if (enabled[kImuRoll] || enabled[kImuPitch]) {
      notes->push_back(!settings.inertial_residual
                           ? "inertial residual off: ImuRoll and ImuPitch fixed at 0"
                           : "no inertial data in the samples: ImuRoll and ImuPitch fixed at 0");
    }
    enabled[kImuRoll] = enabled[kImuPitch] = false;
  }
  bool any_camera[2] = {false, false};
  for (const PreparedSample& p : samples) any_camera[p.joints.camera == CameraId::kTop ? 0 : 1] = true;
  for (int c = 0; c < 2; ++c) {
    if (any_camera[c]) continue;
    const int first = c == 0 ? kTopCameraX : kBottomCameraX;
    if (enabled[first] || enabled[first + 1] || enabled[first + 2]) {
      notes->push_back(std::string("no samples from the ") + (c == 0 ? "top" : "bottom") +
                       " camera: its corrections fixed at 0");
    }
    for (int k = 0; k < 3; ++k) enabled[first + k] = false;
  }
  return enabled;
}

int count_enabled(const ParamMask& mask) {
  return static_cast<int>(std::count(mask.begin(), mask.end(), true));
}

// Input checks (sample_checks.h, then those that need the set-up) and the samples in the form the
// residuals take. `whole_set`: also the set's own rules (size, unique and unrepeated samples).
Prepared prepare(const CalibrationSetup& setup, const SampleSet& set, const CalibrationSettings& settings,
                 bool whole_set = false) {
  const std::string source = samples_source(set);
  if (count_enabled(settings.enabled) == 0) {
    throw util::InputError("calibration settings", "parameters",
                           "no parameter is enabled: nothing to estimate");
  }
  if (set.samples.empty()) throw util::InputError(source, "samples", "no samples");
  if (whole_set) {
    check_sample_set(set);
  } else {
    for (std::size_t i = 0; i < set.samples.size(); ++i) check_sample(set.samples[i], i, source);
  }
  Prepared out;
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    out.samples.push_back(prepare_sample(setup, set.samples[i], i, source, settings));
  }
  out.enabled = reachable_parameters(out.samples, settings, &out.notes);
  if (count_enabled(out.enabled) == 0) {
    throw util::InputError(source, "samples", "no enabled parameter is observable with these samples");
  }
  int residuals = 0;
  for (const PreparedSample& p : out.samples) {
    residuals += 2 * static_cast<int>(p.corners.size());
    if (settings.closed_loop_residual) residuals += 6;
    if (settings.inertial_residual && p.inertial) residuals += 2;
  }
  const int free = count_enabled(out.enabled);
  if (residuals < free) {
    throw util::InputError(source, "samples",
                           std::to_string(residuals) + " residuals for " + std::to_string(free) +
                               " parameters: more samples or corners needed");
  }
  return out;
}

// The cost functions of one sample, in row order: its corners (2 rows each), then the closed
// loop (6) and the inertial residual (2) when on. `is_corner` tells which take the robust loss.
struct SampleCosts {
  std::vector<ceres::CostFunction*> costs;
  std::vector<bool> is_corner;
  int rows = 0;
};

SampleCosts sample_costs(const PreparedSample& s, const MeasurementModel& model,
                         const CalibrationSettings& settings, DiffMode mode,
                         std::vector<std::string>* labels) {
  SampleCosts out;
  const double step = settings.numeric_relative_step;
  const CornerCostFactory corners(model, s.joints, mode, step);
  for (const PreparedCorner& c : s.corners) {
    out.costs.push_back(
        settings.corner_residual == CornerResidual::kImage
            ? corners.image(s.intrinsics, c.corner_in_feet_m, c.detected_px, settings.corner_sigma_px)
            : corners.ground(c.ray_normalized, c.corner_in_feet_m, settings.ground_sigma_m));
    out.is_corner.push_back(true);
    out.rows += 2;
    if (labels) {
      const std::string base = s.id + "/c" + std::to_string(c.id);
      const bool image = settings.corner_residual == CornerResidual::kImage;
      labels->push_back(base + (image ? "/u" : "/x"));
      labels->push_back(base + (image ? "/v" : "/y"));
    }
  }
  if (settings.closed_loop_residual) {
    out.costs.push_back(ClosedLoopError::Create(mode, step, model, s.joints, settings.loop_position_sigma_m,
                                                settings.loop_rotation_sigma_rad));
    out.is_corner.push_back(false);
    out.rows += 6;
    if (labels) {
      for (const char* axis : {"x", "y", "z", "rx", "ry", "rz"}) labels->push_back(s.id + "/loop/" + axis);
    }
  }
  if (settings.inertial_residual && s.inertial) {
    out.costs.push_back(InertialError::Create(mode, step, model, s.joints, s.inertial->roll_rad,
                                              s.inertial->pitch_rad, settings.inertial_sigma_rad));
    out.is_corner.push_back(false);
    out.rows += 2;
    if (labels) {
      labels->push_back(s.id + "/imu/roll");
      labels->push_back(s.id + "/imu/pitch");
    }
  }
  return out;
}

// The joint readings of a sample enter every one of its residuals, so a reading's error (sigma_q
// per joint) correlates them: their covariance is S = I + sigma_q^2 J_q J_q^T (residuals already
// divided by their own sigmas), J_q the derivatives by the 13 readings. Since theta = q + dq,
// J_q is the Jacobian by the joint offsets (HipYawPitch: one reading for both legs).
// One residual block per sample: the stacked residuals and Jacobian of its cost functions,
// multiplied by W = L^-1 (S = L L^T, fixed at a linearisation point), so the squared norm is the
// sample's Mahalanobis distance: generalised least squares.
constexpr std::array<int, 13> kJointReadingParams = {
    kHipYawPitch, kLHipRoll,   kLHipPitch,   kLKneePitch, kLAnklePitch, kLAnkleRoll, kRHipRoll,
    kRHipPitch,   kRKneePitch, kRAnklePitch, kRAnkleRoll, kHeadYaw,     kHeadPitch};

class WhitenedSampleCost final : public ceres::CostFunction {
 public:
  WhitenedSampleCost(SampleCosts costs, Eigen::MatrixXd whitening)
      : costs_(std::move(costs)), whitening_(std::move(whitening)) {
    set_num_residuals(costs_.rows);
    mutable_parameter_block_sizes()->push_back(kNumParams);
  }
  ~WhitenedSampleCost() override {
    for (ceres::CostFunction* c : costs_.costs) delete c;
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int m = costs_.rows;
    Eigen::VectorXd r(m);
    Eigen::Matrix<double, Eigen::Dynamic, kNumParams, Eigen::RowMajor> j(m, kNumParams);
    int row = 0;
    for (const ceres::CostFunction* c : costs_.costs) {
      const int n = c->num_residuals();
      double* jac[1] = {j.data() + row * kNumParams};
      if (!c->Evaluate(parameters, r.data() + row, jacobians ? jac : nullptr)) return false;
      row += n;
    }
    Eigen::Map<Eigen::VectorXd>(residuals, m) = whitening_ * r;
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, kNumParams, Eigen::RowMajor>>(
          jacobians[0], m, kNumParams) = whitening_ * j;
    }
    return true;
  }

 private:
  SampleCosts costs_;
  Eigen::MatrixXd whitening_;
};

// W = L^-1 for S = I + sigma_q^2 J_q J_q^T at x; identity for sigma_q = 0.
Eigen::MatrixXd sample_whitening(const SampleCosts& costs, const ParamVector& x, double joint_sigma_rad) {
  const int m = costs.rows;
  if (joint_sigma_rad <= 0) return Eigen::MatrixXd::Identity(m, m);
  Eigen::VectorXd r(m);
  Eigen::Matrix<double, Eigen::Dynamic, kNumParams, Eigen::RowMajor> j(m, kNumParams);
  const double* params[1] = {x.data()};
  int row = 0;
  for (const ceres::CostFunction* c : costs.costs) {
    double* jac[1] = {j.data() + row * kNumParams};
    if (!c->Evaluate(params, r.data() + row, jac)) {
      throw std::runtime_error(
          "the residuals cannot be evaluated at the estimate (a corner behind the camera?)");
    }
    row += c->num_residuals();
  }
  Eigen::MatrixXd jq(m, static_cast<Eigen::Index>(kJointReadingParams.size()));
  for (std::size_t k = 0; k < kJointReadingParams.size(); ++k)
    jq.col(static_cast<Eigen::Index>(k)) = j.col(kJointReadingParams[k]);
  const Eigen::MatrixXd s =
      Eigen::MatrixXd::Identity(m, m) + joint_sigma_rad * joint_sigma_rad * jq * jq.transpose();
  const Eigen::LLT<Eigen::MatrixXd> llt(s);
  return llt.matrixL().solve(Eigen::MatrixXd::Identity(m, m));
}

enum class Weighting {
  kRobust,    // every residual on its own, Huber loss on corners (the robust solve)
  kPlain,     // every residual on its own, no loss (Jacobians for analysis)
  kWhitened,  // one block per sample, whitened for the joint readings' error (GLS), no loss
};

// Adds every residual block; returns the number of scalar residuals. Row labels are appended
// when `labels` is given. kWhitened needs one whitening matrix per sample.
int add_residuals(ceres::Problem& problem, double* x, const Prepared& prepared, const MeasurementModel& model,
                  const CalibrationSettings& settings, DiffMode mode, Weighting weighting,
                  std::vector<std::string>* labels, const std::vector<Eigen::MatrixXd>* whitening = nullptr) {
  int rows = 0;
  for (std::size_t i = 0; i < prepared.samples.size(); ++i) {
    SampleCosts costs = sample_costs(prepared.samples[i], model, settings, mode, labels);
    rows += costs.rows;
    if (weighting == Weighting::kWhitened) {
      problem.AddResidualBlock(new WhitenedSampleCost(std::move(costs), (*whitening)[i]), nullptr, x);
      continue;
    }
    for (std::size_t k = 0; k < costs.costs.size(); ++k) {
      ceres::LossFunction* loss = weighting == Weighting::kRobust && costs.is_corner[k]
                                      ? new ceres::HuberLoss(settings.huber_threshold_sigmas)
                                      : nullptr;
      problem.AddResidualBlock(costs.costs[k], loss, x);
    }
  }
  return rows;
}

std::vector<Eigen::MatrixXd> whitening_at(const Prepared& prepared, const MeasurementModel& model,
                                          const CalibrationSettings& settings, const ParamVector& x) {
  std::vector<Eigen::MatrixXd> out;
  for (const PreparedSample& s : prepared.samples) {
    const SampleCosts costs = sample_costs(s, model, settings, DiffMode::kAutomatic, nullptr);
    out.push_back(sample_whitening(costs, x, settings.joint_sigma_rad));
    for (ceres::CostFunction* c : costs.costs) delete c;
  }
  return out;
}

// Holds parameter i constant unless free[i]. Returns false when nothing is free.
bool set_free_parameters(ceres::Problem& problem, double* x, const ParamMask& free) {
  std::vector<int> constant;
  for (int i = 0; i < kNumParams; ++i) {
    if (!free[i]) constant.push_back(i);
  }
  if (static_cast<int>(constant.size()) == kNumParams) {
    problem.SetParameterBlockConstant(x);
    return false;
  }
  if (!constant.empty()) problem.SetManifold(x, new ceres::SubsetManifold(kNumParams, constant));
  return true;
}

ceres::Solver::Options solver_options(const CalibrationSettings& settings) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = settings.max_iterations;
  options.function_tolerance = settings.function_tolerance;
  options.gradient_tolerance = settings.gradient_tolerance;
  options.parameter_tolerance = settings.parameter_tolerance;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("solver options: " + error);
  return options;
}

struct Statistics {
  std::vector<SampleStats> samples;
  std::vector<CornerStats> corners;
  double rms_px = 0, max_px = 0, ground_rms_m = 0, max_loop_position_m = 0, max_loop_rotation_rad = 0;
};

Statistics statistics(const Prepared& prepared, const MeasurementModel& model, const ParamVector& x) {
  Statistics st;
  double sum_px2 = 0, sum_ground2 = 0;
  int n_px = 0, n_ground = 0;
  for (std::size_t i = 0; i < prepared.samples.size(); ++i) {
    const PreparedSample& s = prepared.samples[i];
    SampleStats ss;
    ss.id = s.id;
    ss.camera = s.camera;
    ss.corners = static_cast<int>(s.corners.size());
    double sample_px2 = 0, sample_ground2 = 0;
    int sample_ground = 0;
    for (const PreparedCorner& c : s.corners) {
      CornerStats cs;
      cs.sample = static_cast<int>(i);
      cs.corner_id = c.id;
      const ReprojectionError reprojection(model, s.joints, s.intrinsics, c.corner_in_feet_m, c.detected_px,
                                           1.0);
      if (!reprojection(x.data(), cs.reprojection_px.data())) cs.reprojection_px.setConstant(std::nan(""));
      Eigen::Vector2d ray;
      try {
        ray = s.intrinsics.undistort_to_normalized(c.detected_px);
        const GroundPlaneError ground(model, s.joints, ray, c.corner_in_feet_m, 1.0);
        if (!ground(x.data(), cs.ground_m.data())) cs.ground_m.setConstant(std::nan(""));
      } catch (const std::invalid_argument&) {
        cs.ground_m.setConstant(std::nan(""));
      }
      const double e2 = cs.reprojection_px.squaredNorm();
      sample_px2 += e2;
      ss.max_px = std::max(ss.max_px, std::sqrt(e2));
      if (std::isfinite(cs.ground_m.x())) {
        sample_ground2 += cs.ground_m.squaredNorm();
        ++sample_ground;
      }
      st.corners.push_back(cs);
    }
    ss.rms_px = std::sqrt(sample_px2 / std::max<std::size_t>(1, s.corners.size()));
    ss.ground_rms_m = sample_ground > 0 ? std::sqrt(sample_ground2 / sample_ground) : std::nan("");
    sum_px2 += sample_px2;
    n_px += static_cast<int>(s.corners.size());
    sum_ground2 += sample_ground2;
    n_ground += sample_ground;
    st.max_px = std::max(st.max_px, ss.max_px);

    const kinematics::Transformd predicted = model.right_sole_in_feet(x.data(), s.joints);
    const kinematics::Transformd& known = model.feet().right_sole_in_feet;
    ss.loop_position_m = (predicted.translation - known.translation).norm();
    ss.loop_rotation_rad = Eigen::AngleAxisd(known.rotation.transpose() * predicted.rotation).angle();
    st.max_loop_position_m = std::max(st.max_loop_position_m, ss.loop_position_m);
    st.max_loop_rotation_rad = std::max(st.max_loop_rotation_rad, ss.loop_rotation_rad);
    if (s.inertial) {
      const InertialError inertial(model, s.joints, s.inertial->roll_rad, s.inertial->pitch_rad, 1.0);
      double r[2];
      inertial(x.data(), r);
      ss.inertial_roll_rad = r[0];
      ss.inertial_pitch_rad = r[1];
    }
    st.samples.push_back(ss);
  }
  st.rms_px = std::sqrt(sum_px2 / std::max(1, n_px));
  st.ground_rms_m = n_ground > 0 ? std::sqrt(sum_ground2 / n_ground) : std::nan("");
  return st;
}

struct StartOutcome {
  ParamVector x{};
  bool converged = false;
  std::string termination;
  double final_cost = 0;
  Statistics stats;
  bool acceptable = false;
};

bool acceptable_fit(const Statistics& st, const CalibrationSettings& settings) {
  return st.rms_px <= settings.max_rms_px && st.max_loop_position_m <= settings.max_loop_position_m;
}

Eigen::MatrixXd dense_jacobian(const Prepared& prepared, const MeasurementModel& model,
                               const CalibrationSettings& settings, ParamVector x, Eigen::VectorXd* residuals,
                               std::vector<std::string>* labels, Weighting weighting = Weighting::kPlain,
                               const std::vector<Eigen::MatrixXd>* whitening = nullptr) {
  ceres::Problem problem;
  add_residuals(problem, x.data(), prepared, model, settings, DiffMode::kAutomatic, weighting, labels,
                whitening);
  ceres::CRSMatrix crs;
  std::vector<double> r;
  double cost = 0;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &r, nullptr, &crs)) {
    throw std::runtime_error(
        "the residuals cannot be evaluated at the given parameters (a corner behind the camera?)");
  }
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) jac(row, crs.cols[k]) = crs.values[k];
  }
  if (residuals) *residuals = Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
  return jac;
}

}  // namespace

SampleKinematics sample_kinematics(const CalibrationSample& s, const std::string& where) {
  auto get = [&](const std::string& name) {
    const auto it = s.joint_angles_rad.find(name);
    if (it == s.joint_angles_rad.end()) {
      throw util::InputError(where, "joint_angles_rad." + name, "joint '" + name + "' missing");
    }
    if (!std::isfinite(it->second)) {
      throw util::InputError(where, "joint_angles_rad." + name, "joint '" + name + "' is NaN or infinite");
    }
    return it->second;
  };
  for (const auto& [name, value] : s.joint_angles_rad) {
    if (name == robot::kHipYawPitchMirror) continue;
    if (!robot::joint_index(name)) {
      throw util::InputError(where, "joint_angles_rad." + name, "unknown joint '" + name + "'");
    }
    (void)value;
  }
  SampleKinematics k;
  for (int i = 0; i < 6; ++i) k.left_rad[i] = get(kinematics::kLeftLegJointNames[i]);
  k.right_rad[0] = k.left_rad[0];  // one encoder for both hip yaw-pitch joints
  for (int i = 1; i < 6; ++i) k.right_rad[i] = get(kinematics::kRightLegJointNames[i]);
  for (int i = 0; i < 2; ++i) k.head_rad[i] = get(kinematics::kHeadJointNames[i]);
  const auto mirror = s.joint_angles_rad.find(std::string(robot::kHipYawPitchMirror));
  if (mirror != s.joint_angles_rad.end() && !(std::abs(mirror->second - k.left_rad[0]) <= 1e-6)) {
    throw util::InputError(where, "joint_angles_rad.RHipYawPitch",
                           "RHipYawPitch differs from LHipYawPitch, but both are one encoder");
  }
  return k;
}

namespace {

// --- calibrate(), phase by phase -----------------------------------------------------------------

constexpr int kJointNoiseRounds = 2;  // whitening at the robust solution, then once at the new estimate
constexpr double kCovarianceMinReciprocalCondition = 1e-14;
constexpr double kTaskNearDistanceM = 1.0;  // the verdict's two ground distances (TaskStd)
constexpr double kTaskFarDistanceM = 3.0;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Stage> stages_or_default(const CalibrationSettings& settings) {
  if (!settings.stages.empty()) return settings.stages;
  return {Stage{"all", true, true, true, true}};
}

// One start of the robust solve: every stage in turn from `x0`. Stage reports go to `result`.
StartOutcome solve_one_start(const Prepared& prepared, const MeasurementModel& model,
                             const CalibrationSettings& settings, const ceres::Solver::Options& options,
                             const std::vector<Stage>& stages, int start, const ParamVector& x0, bool* usable,
                             CalibrationResult& result) {
  StartOutcome outcome;
  outcome.x = x0;
  *usable = true;
  for (const Stage& stage : stages) {
    ParamMask free{};
    for (int i = 0; i < kNumParams; ++i) free[i] = prepared.enabled[i] && stage.frees(i);
    ceres::Problem problem;
    ParamVector trial = outcome.x;
    add_residuals(problem, trial.data(), prepared, model, settings, settings.diff, Weighting::kRobust,
                  nullptr);
    if (!set_free_parameters(problem, trial.data(), free)) continue;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    const StageReport report = stage_report(stage.name, start, summary);
    result.stages.push_back(report);
    outcome.termination = report.termination;
    outcome.converged = summary.termination_type == ceres::CONVERGENCE && report.usable;
    outcome.final_cost = summary.final_cost;
    if (!report.usable) {
      *usable = false;
      break;
    }
    outcome.x = trial;
  }
  return outcome;
}

// Robust solve (Huber loss on the corners) from zero offsets, then from random offsets until a
// start is acceptable; the best start, or nothing when no start gave a usable solution.
std::optional<StartOutcome> robust_solve(const Prepared& prepared, const MeasurementModel& model,
                                         const CalibrationSettings& settings,
                                         const ceres::Solver::Options& options, CalibrationResult& result) {
  const std::vector<Stage> stages = stages_or_default(settings);
  std::mt19937 rng(settings.start_seed);
  std::uniform_real_distribution<double> uniform(-settings.start_range_rad, settings.start_range_rad);
  std::optional<StartOutcome> best;
  for (int start = 0; start < settings.max_starts; ++start) {
    ParamVector x0{};
    x0.fill(0.0);
    if (start > 0) {
      for (int i = 0; i < kNumParams; ++i) x0[i] = prepared.enabled[i] ? uniform(rng) : 0.0;
    }
    bool usable = true;
    StartOutcome outcome =
        solve_one_start(prepared, model, settings, options, stages, start, x0, &usable, result);
    result.starts_tried = start + 1;
    if (!usable) continue;
    outcome.stats = statistics(prepared, model, outcome.x);
    outcome.acceptable = outcome.converged && acceptable_fit(outcome.stats, settings);
    const bool better = !best || (outcome.acceptable && !best->acceptable) ||
                        (outcome.acceptable == best->acceptable && outcome.final_cost < best->final_cost);
    if (better) {
      best = outcome;
      result.chosen_start = start;
    }
    if (outcome.acceptable) break;
  }
  return best;
}

// The samples without the corners beyond settings.outlier_sigmas at the robust solution; a sample
// left with too few corners is kept whole. Notes say what was left out.
Prepared without_outliers(const Prepared& prepared, const Statistics& stats,
                          const CalibrationSettings& settings, std::vector<std::string>* notes) {
  Prepared fit = prepared;
  int dropped = 0, kept_samples = 0;
  std::size_t corner_index = 0;
  for (PreparedSample& s : fit.samples) {
    std::vector<PreparedCorner> inliers;
    for (const PreparedCorner& c : s.corners) {
      const CornerStats& cs = stats.corners[corner_index++];
      const double z = settings.corner_residual == CornerResidual::kImage
                           ? cs.reprojection_px.norm() / settings.corner_sigma_px
                           : cs.ground_m.norm() / settings.ground_sigma_m;
      if (std::isfinite(z) && z <= settings.outlier_sigmas) inliers.push_back(c);
    }
    if (static_cast<int>(inliers.size()) >= settings.min_corners_per_sample) {
      dropped += static_cast<int>(s.corners.size() - inliers.size());
      s.corners = std::move(inliers);
    } else {
      ++kept_samples;
    }
  }
  if (dropped > 0) {
    notes->push_back(std::to_string(dropped) + " corner(s) beyond " + fmt(settings.outlier_sigmas, 1) +
                     " sigma left out of the generalised least-squares step");
  }
  if (kept_samples > 0) {
    notes->push_back(
        std::to_string(kept_samples) +
        " sample(s) with too few inlier corners kept whole in the generalised least-squares step");
  }
  return fit;
}

// The estimate after the optional generalised least-squares step, and the problem it was fitted on.
struct Refined {
  ParamVector x{};
  bool converged = false;
  std::string termination;
  Prepared fit;
  std::optional<std::vector<Eigen::MatrixXd>> whitening;  // set when the GLS step was used

  const Prepared& final_problem(const Prepared& prepared) const { return whitening ? fit : prepared; }
  Weighting weighting() const { return whitening ? Weighting::kWhitened : Weighting::kRobust; }
  const std::vector<Eigen::MatrixXd>* whitening_or_null() const { return whitening ? &*whitening : nullptr; }
};

// Generalised least squares for the joint readings' error, from the robust solution, on the
// corners that are not outliers; the whitening is taken again at the new estimate once.
Refined refine_for_joint_noise(const Prepared& prepared, const StartOutcome& best,
                               const MeasurementModel& model, const CalibrationSettings& settings,
                               const ceres::Solver::Options& options, CalibrationResult& result) {
  Refined out;
  out.x = best.x;
  out.converged = best.converged;
  out.termination = best.termination;
  if (!(settings.joint_sigma_rad > 0 && best.converged)) {
    out.fit = prepared;
    return out;
  }
  out.fit = without_outliers(prepared, best.stats, settings, &result.notes);
  for (int round = 0; round < kJointNoiseRounds; ++round) {
    std::vector<Eigen::MatrixXd> w = whitening_at(out.fit, model, settings, out.x);
    ceres::Problem problem;
    ParamVector trial = out.x;
    add_residuals(problem, trial.data(), out.fit, model, settings, settings.diff, Weighting::kWhitened,
                  nullptr, &w);
    set_free_parameters(problem, trial.data(), prepared.enabled);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    const StageReport report =
        stage_report("joint-noise GLS " + std::to_string(round + 1), result.chosen_start, summary);
    result.stages.push_back(report);
    if (!report.usable) {
      result.notes.push_back("generalised least-squares step failed (" + report.termination +
                             "): the robust solution is reported");
      out.whitening.reset();
      out.x = best.x;
      break;
    }
    out.x = trial;
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.termination = report.termination;
    out.whitening = std::move(w);
  }
  if (out.whitening)
    out.whitening = whitening_at(out.fit, model, settings, out.x);  // the weights at the estimate
  return out;
}

void record_fit(const Statistics& stats, CalibrationResult& result) {
  result.rms_px = stats.rms_px;
  result.max_px = stats.max_px;
  result.ground_rms_m = stats.ground_rms_m;
  result.max_loop_position_m = stats.max_loop_position_m;
  result.max_loop_rotation_rad = stats.max_loop_rotation_rad;
  result.samples = stats.samples;
  result.corners = stats.corners;
}

std::vector<int> enabled_indices(const ParamMask& enabled) {
  std::vector<int> out;
  for (int i = 0; i < kNumParams; ++i) {
    if (enabled[i]) out.push_back(i);
  }
  return out;
}

// Conditioning of the weighted Jacobian restricted to the estimated parameters; sets
// result.residuals and result.condition_number.
void record_conditioning(const Prepared& prepared, const Refined& refined, const MeasurementModel& model,
                         const CalibrationSettings& settings, const std::vector<int>& free_params,
                         CalibrationResult& result) {
  const Prepared& problem = refined.final_problem(prepared);
  Eigen::VectorXd r;
  const Eigen::MatrixXd full =
      dense_jacobian(problem, model, settings, refined.x, &r, nullptr, Weighting::kPlain, nullptr);
  const Eigen::MatrixXd weighted = refined.whitening
                                       ? dense_jacobian(problem, model, settings, refined.x, &r, nullptr,
                                                        Weighting::kWhitened, refined.whitening_or_null())
                                       : full;
  result.residuals = static_cast<int>(weighted.rows());
  Eigen::MatrixXd jac(weighted.rows(), static_cast<Eigen::Index>(free_params.size()));
  for (std::size_t k = 0; k < free_params.size(); ++k)
    jac.col(static_cast<Eigen::Index>(k)) = weighted.col(free_params[k]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac);
  const Eigen::VectorXd sv = svd.singularValues();
  result.condition_number =
      sv.size() == 0 ? 0.0 : (sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY);
}

// The cost and the covariance at the solution, exact derivatives, weighted as in the final solve;
// the standard deviations scaled by max(1, sqrt(reduced chi^2)).
void record_covariance(const Prepared& prepared, const Refined& refined, const MeasurementModel& model,
                       const CalibrationSettings& settings, const std::vector<int>& free_params,
                       CalibrationResult& result) {
  result.std_rad.fill(std::nan(""));
  ceres::Problem problem;
  ParamVector xc = refined.x;
  add_residuals(problem, xc.data(), refined.final_problem(prepared), model, settings, DiffMode::kAutomatic,
                refined.weighting(), nullptr, refined.whitening_or_null());
  set_free_parameters(problem, xc.data(), prepared.enabled);
  double cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  result.final_cost = cost;
  const int dof = result.residuals - result.free_parameters;
  result.reduced_chi2 = dof > 0 ? 2.0 * result.final_cost / dof : std::nan("");
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.null_space_rank = 0;  // a rank-deficient problem fails instead of hiding a direction
  cov_options.min_reciprocal_condition_number = kCovarianceMinReciprocalCondition;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{xc.data(), xc.data()}};
  if (free_params.empty() || !covariance.Compute(blocks, &problem)) return;
  const int n = static_cast<int>(free_params.size());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n, n);
  if (!covariance.GetCovarianceBlockInTangentSpace(xc.data(), xc.data(), c.data())) return;
  result.covariance_ok = true;
  result.std_scale = std::isfinite(result.reduced_chi2) ? std::max(1.0, std::sqrt(result.reduced_chi2)) : 1.0;
  result.covariance_rad2 = c * (result.std_scale * result.std_scale);
  result.covariance_params = free_params;
  for (int k = 0; k < n; ++k) result.std_rad[free_params[k]] = std::sqrt(result.covariance_rad2(k, k));
}

// Task-oriented figures: the top camera in the working stance, one sigma from the covariance,
// sensitivities taken at the estimate.
void record_task_std(const CalibrationSetup& setup, const CalibrationSettings& settings,
                     CalibrationResult& result) {
  if (!result.covariance_ok) return;
  try {
    const TaskSensitivity sensitivity =
        task_sensitivity(setup, settings.feet, kinematics::CameraId::kTop, result.estimate_rad,
                         {kTaskNearDistanceM, kTaskFarDistanceM});
    const TaskFigures bounds = task_bounds(sensitivity, result.covariance_rad2, result.covariance_params);
    result.task_std.available = true;
    result.task_std.ground_1m_m = bounds.ground_m[0];
    result.task_std.ground_3m_m = bounds.ground_m[1];
    result.task_std.torso_roll_rad = bounds.torso_roll_rad;
    result.task_std.torso_pitch_rad = bounds.torso_pitch_rad;
  } catch (const std::exception& e) {
    result.notes.push_back(std::string("task-oriented figures not available: ") + e.what());
  }
}

std::string deg_text(double rad) { return fmt(util::rad_to_deg(rad)); }

// Verdict: converged, residuals within bounds, covariance computable and well conditioned, the
// task-oriented precision met, no single parameter too uncertain.
Verdict judge(const CalibrationResult& result, const CalibrationSettings& settings,
              const std::vector<int>& free_params) {
  Verdict v;
  if (!result.converged) {
    v.reasons.push_back("not converged: final stage ended with " + result.termination + " after " +
                        std::to_string(result.starts_tried) + " start(s)");
  }
  if (result.rms_px > settings.max_rms_px) {
    v.reasons.push_back("residual too high: corner RMS " + fmt(result.rms_px) + " px > " +
                        fmt(settings.max_rms_px) + " px");
  }
  if (settings.closed_loop_residual && result.max_loop_position_m > settings.max_loop_position_m) {
    v.reasons.push_back("residual too high: right-foot loop error " + fmt(result.max_loop_position_m * 1e3) +
                        " mm > " + fmt(settings.max_loop_position_m * 1e3) + " mm");
  }
  if (!result.covariance_ok) {
    v.reasons.push_back("ill-conditioned: the covariance cannot be computed (rank-deficient Jacobian)");
  } else {
    if (result.condition_number > settings.max_condition_number) {
      v.reasons.push_back("ill-conditioned: condition number " + fmt(result.condition_number, 0) + " > " +
                          fmt(settings.max_condition_number, 0));
    }
    if (result.task_std.available) {
      const TaskStd& t = result.task_std;
      if (t.ground_1m_m > settings.max_ground_std_1m_m || t.ground_3m_m > settings.max_ground_std_3m_m) {
        v.reasons.push_back("imprecise: top camera ground projection std " + fmt(t.ground_1m_m * 1e3, 1) +
                            " mm at 1 m, " + fmt(t.ground_3m_m * 1e3, 1) + " mm at 3 m > " +
                            fmt(settings.max_ground_std_1m_m * 1e3, 1) + " / " +
                            fmt(settings.max_ground_std_3m_m * 1e3, 1) + " mm");
      }
      if (std::max(t.torso_roll_rad, t.torso_pitch_rad) > settings.max_torso_std_rad) {
        v.reasons.push_back("imprecise: torso orientation std " + deg_text(t.torso_roll_rad) + " / " +
                            deg_text(t.torso_pitch_rad) + " deg (roll / pitch) > " +
                            deg_text(settings.max_torso_std_rad) + " deg");
      }
    }
    for (int p : free_params) {
      if (result.std_rad[p] > settings.max_std_rad) {
        v.reasons.push_back("ill-conditioned: " + std::string(kParamNames[p]) + " std " +
                            deg_text(result.std_rad[p]) + " deg > " + deg_text(settings.max_std_rad) +
                            " deg");
      }
    }
  }
  v.accepted = v.reasons.empty();
  return v;
}

}  // namespace

void validate_samples(const CalibrationSetup& setup, const SampleSet& samples,
                      const CalibrationSettings& settings) {
  prepare(setup, samples, settings, true);
}

CalibrationResult calibrate(const CalibrationSetup& setup, const SampleSet& set,
                            const CalibrationSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  const Prepared prepared = prepare(setup, set, settings, true);
  const MeasurementModel model(setup.model, settings.feet);
  const ceres::Solver::Options options = solver_options(settings);

  CalibrationResult result;
  result.robot_id = set.robot_id;
  result.enabled = prepared.enabled;
  result.notes = prepared.notes;
  result.truth_rad = set.truth_rad;
  result.diff = settings.diff;
  result.corner_residual = settings.corner_residual;
  result.hip_yaw_pitch_model = hip_yaw_pitch_model(prepared.enabled);

  const std::optional<StartOutcome> best = robust_solve(prepared, model, settings, options, result);
  if (!best) {
    result.verdict.accepted = false;
    result.verdict.reasons.push_back("not converged: no start gave a usable solution");
    result.std_rad.fill(std::nan(""));
    result.solve_time_s = seconds_since(t0);
    return result;
  }
  const Refined refined = refine_for_joint_noise(prepared, *best, model, settings, options, result);
  result.estimate_rad = refined.x;
  result.converged = refined.converged;
  result.termination = refined.termination;
  result.joint_sigma_rad = refined.whitening ? settings.joint_sigma_rad : 0.0;
  record_fit(statistics(prepared, model, refined.x), result);

  const std::vector<int> free_params = enabled_indices(prepared.enabled);
  result.free_parameters = static_cast<int>(free_params.size());
  record_conditioning(prepared, refined, model, settings, free_params, result);
  record_covariance(prepared, refined, model, settings, free_params, result);
  record_task_std(setup, settings, result);
  result.verdict = judge(result, settings, free_params);
  result.solve_time_s = seconds_since(t0);
  return result;
}

Verdict judge_calibration(const CalibrationResult& result, const CalibrationSettings& settings) {
  return judge(result, settings, enabled_indices(result.enabled));
}

double objective(const CalibrationSetup& setup, const SampleSet& samples, const CalibrationSettings& settings,
                 const ParamVector& params) {
  const Prepared prepared = prepare(setup, samples, settings);
  const MeasurementModel model(setup.model, settings.feet);
  ceres::Problem problem;
  ParamVector x = params;
  if (settings.joint_sigma_rad > 0) {
    const std::vector<Eigen::MatrixXd> w = whitening_at(prepared, model, settings, x);
    add_residuals(problem, x.data(), prepared, model, settings, DiffMode::kAutomatic, Weighting::kWhitened,
                  nullptr, &w);
  } else {
    add_residuals(problem, x.data(), prepared, model, settings, DiffMode::kAutomatic, Weighting::kRobust,
                  nullptr);
  }
  double cost = 0;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr)) {
    throw std::runtime_error(
        "the residuals cannot be evaluated at the given parameters (a corner behind the camera?)");
  }
  return cost;
}

ResidualJacobian residual_jacobian(const CalibrationSetup& setup, const SampleSet& samples,
                                   const CalibrationSettings& settings, const ParamVector& params) {
  const Prepared prepared = prepare(setup, samples, settings);
  const MeasurementModel model(setup.model, settings.feet);
  ResidualJacobian out;
  out.jacobian = dense_jacobian(prepared, model, settings, params, &out.residuals, &out.row_labels);
  return out;
}

}  // namespace naoloop::calibration
