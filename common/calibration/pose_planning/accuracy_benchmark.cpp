#include "calibration/pose_planning/accuracy_benchmark.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "platform/util/angles.h"

namespace naoloop::pose_planning {
namespace {

using calibration::kNumParams;
using calibration::ParamVector;

// Wire names of the approach joints (approach_joint_params() order).
const std::array<const char*, kApproachJoints> kApproachJointNames = {
    "LHipYawPitch", "LHipRoll",   "LHipPitch",   "LKneePitch", "LAnklePitch", "LAnkleRoll", "RHipRoll",
    "RHipPitch",    "RKneePitch", "RAnklePitch", "RAnkleRoll", "HeadYaw",     "HeadPitch"};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string distance_key(double d) {
  std::ostringstream s;
  s << d << "m";
  return s.str();
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

void check_options(const BenchmarkOptions& o, const std::vector<CalibrationPose>& poses) {
  if (o.trials < 1) throw std::invalid_argument("trials must be >= 1");
  if (poses.empty()) throw std::invalid_argument("no poses");
  if (!(o.noise_px > 0) || !(o.inertial_noise_rad > 0) || !(o.template_position_m > 0) ||
      !(o.template_rotation_rad > 0)) {
    throw std::invalid_argument(
        "corner, inertial and template noise must be > 0 (they are the estimator's sigmas and the bound's "
        "noise)");
  }
  if (o.joint_noise_rad < 0 || o.backlash_rad < 0 || !(o.init_error_rad >= 0)) {
    throw std::invalid_argument("encoder noise, backlash and initial error must be >= 0");
  }
  if (o.modes.empty()) throw std::invalid_argument("no derivative mode");
}

// What one derivative mode gathers over the trials (n parameters, nd task distances).
struct Accumulator {
  int successes = 0;
  int local_minima = 0;
  int accepted = 0;
  std::vector<std::string> rejections;
  std::vector<double> sum_error2, max_error;
  std::vector<double> ground_error2;
  double torso_roll2 = 0, torso_pitch2 = 0;
  std::vector<double> all_error2, all_ground2;
  double all_roll2 = 0, all_pitch2 = 0;
  std::vector<double> times_ms, iterations;
  double starts = 0;

  Accumulator(std::size_t n, std::size_t nd)
      : sum_error2(n, 0.0),
        max_error(n, 0.0),
        ground_error2(nd, 0.0),
        all_error2(n, 0.0),
        all_ground2(nd, 0.0) {}
};

// The bound's variances summed over the trials.
struct BoundSums {
  std::vector<double> variance, ground_variance;
  double torso_roll_variance = 0, torso_pitch_variance = 0;
};

// One trial's samples: a pose each, the template's right sole perturbed, read with the backlash of
// the pose's approach.
calibration::SampleSet simulate_samples(const calibration::CalibrationSetup& setup,
                                        const calibration::CalibrationSettings& settings,
                                        const std::vector<calibration::SyntheticPose>& synthetic,
                                        const BacklashSides& sides, const BenchmarkOptions& o,
                                        const ParamVector& hidden, const ParamVector& truth,
                                        std::mt19937& rng, std::normal_distribution<double>& normal) {
  calibration::SampleSet samples;
  samples.robot_id = "benchmark";
  samples.truth_rad = truth;
  for (std::size_t k = 0; k < synthetic.size(); ++k) {
    kinematics::FeetPlacement feet = settings.feet;
    const Eigen::Vector3d dt(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d dr =
        o.template_rotation_rad * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    feet.right_sole_in_feet.translation += o.template_position_m * dt;
    if (dr.norm() > 0) {
      feet.right_sole_in_feet.rotation =
          feet.right_sole_in_feet.rotation * Eigen::AngleAxisd(dr.norm(), dr.normalized()).toRotationMatrix();
    }
    calibration::SyntheticOptions so;
    so.hidden_offsets_rad = hidden;
    so.pixel_noise_px = o.noise_px;
    so.joint_noise_rad = o.joint_noise_rad;
    so.inertial_noise_rad = o.inertial_noise_rad;
    so.seed = rng();
    so.check_joint_limits = false;
    so.min_corners = settings.min_corners_per_sample;
    calibration::SampleSet one = calibration::make_synthetic_samples(setup, feet, {synthetic[k]}, so);
    if (one.samples.empty()) {
      throw std::invalid_argument("pose " + std::to_string(k) + ": the camera sees too few marker corners");
    }
    calibration::CalibrationSample s = std::move(one.samples.front());
    s.id = std::string("s") + (k < 10 ? "0" : "") + std::to_string(k);
    for (int j = 0; j < kApproachJoints; ++j) {
      s.joint_angles_rad.at(kApproachJointNames[static_cast<std::size_t>(j)]) -=
          o.backlash_rad * sides.poses[k][static_cast<std::size_t>(j)];
    }
    samples.samples.push_back(std::move(s));
  }
  return samples;
}

// The bound at the truth: the covariance of the whitened Fisher information of the noise-free
// samples; its variances and task bounds added to `sums`.
Eigen::MatrixXd bound_at_truth(const calibration::CalibrationSetup& setup,
                               const calibration::CalibrationSettings& settings,
                               const std::vector<calibration::SyntheticPose>& synthetic,
                               const BenchmarkOptions& o, const std::vector<int>& params, int poses,
                               const ParamVector& truth, BoundSums& sums) {
  const std::size_t n = params.size();
  calibration::SyntheticOptions exact;
  exact.hidden_offsets_rad = truth;
  exact.check_joint_limits = false;
  exact.min_corners = 0;
  const calibration::SampleSet noise_free =
      calibration::make_synthetic_samples(setup, settings.feet, synthetic, exact);
  const calibration::ResidualJacobian rj = calibration::residual_jacobian(setup, noise_free, settings, truth);
  const Eigen::MatrixXd j = whitened_jacobian(rj, params, o.joint_noise_rad);
  const ObservabilityReport obs = analyse_jacobian(j, params, poses);
  if (!obs.full_rank()) {
    throw std::invalid_argument("the pose set is rank deficient (" + std::to_string(obs.rank) + " of " +
                                std::to_string(n) + "): no bound; check it with naoloop observe");
  }
  const Eigen::MatrixXd covariance = (j.transpose() * j).inverse();
  for (std::size_t i = 0; i < n; ++i)
    sums.variance[i] += covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
  const TaskSensitivity sensitivity =
      task_sensitivity(setup, settings.feet, kinematics::CameraId::kTop, truth, o.task_distances_m);
  const TaskFigures tb = task_bounds(sensitivity, covariance, params);
  for (std::size_t d = 0; d < o.task_distances_m.size(); ++d)
    sums.ground_variance[d] += tb.ground_m[d] * tb.ground_m[d];
  sums.torso_roll_variance += tb.torso_roll_rad * tb.torso_roll_rad;
  sums.torso_pitch_variance += tb.torso_pitch_rad * tb.torso_pitch_rad;
  return covariance;
}

// Solves one trial with one derivative mode and scores it against the truth and the bound.
void solve_and_score(const calibration::CalibrationSetup& setup, const calibration::SampleSet& samples,
                     const calibration::CalibrationSettings& settings, calibration::DiffMode mode,
                     const BenchmarkOptions& o, const std::vector<int>& params, const ParamVector& truth,
                     double truth_cost, const Eigen::MatrixXd& covariance, Accumulator& a) {
  const std::size_t n = params.size();
  const std::size_t nd = o.task_distances_m.size();
  calibration::CalibrationSettings s = settings;
  s.diff = mode;
  const auto solve_start = std::chrono::steady_clock::now();
  calibration::CalibrationResult r = calibration::calibrate(setup, samples, s);
  const double solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - solve_start).count();
  a.times_ms.push_back(solve_ms);
  if (!(calibration::objective(setup, samples, s, r.estimate_rad) <= truth_cost * (1.0 + 1e-9) + 1e-12))
    ++a.local_minima;
  if (r.verdict.accepted) {
    ++a.accepted;
  } else if (a.rejections.size() < 5 && !r.verdict.reasons.empty()) {
    a.rejections.push_back(r.verdict.reasons.front());
  }
  int iterations = 0;
  for (const auto& stage : r.stages) iterations += stage.iterations;
  a.iterations.push_back(iterations);
  a.starts += r.starts_tried;
  bool success = true;
  std::vector<double> error(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int p = params[i];
    error[i] = r.estimate_rad[p] - truth[p];
    a.max_error[i] = std::max(a.max_error[i], std::abs(error[i]));
    const double bound = std::sqrt(covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
    if (!(std::abs(error[i]) <= std::max(o.success_abs_rad, o.success_bounds * bound))) success = false;
  }
  const TaskFigures te = task_errors(setup, settings.feet, kinematics::CameraId::kTop, truth, r.estimate_rad,
                                     o.task_distances_m);
  for (std::size_t i = 0; i < n; ++i) a.all_error2[i] += error[i] * error[i];
  for (std::size_t d = 0; d < nd; ++d) a.all_ground2[d] += te.ground_m[d] * te.ground_m[d];
  a.all_roll2 += te.torso_roll_rad * te.torso_roll_rad;
  a.all_pitch2 += te.torso_pitch_rad * te.torso_pitch_rad;
  if (!success) return;
  ++a.successes;
  for (std::size_t i = 0; i < n; ++i) a.sum_error2[i] += error[i] * error[i];
  for (std::size_t d = 0; d < nd; ++d) a.ground_error2[d] += te.ground_m[d] * te.ground_m[d];
  a.torso_roll2 += te.torso_roll_rad * te.torso_roll_rad;
  a.torso_pitch2 += te.torso_pitch_rad * te.torso_pitch_rad;
}

// One mode's figures over `trials` trials (RMS over the successes, and over every trial).
ModeStatistics mode_statistics(const Accumulator& a, calibration::DiffMode mode, double trials,
                               const BenchmarkResult& result, std::size_t nd) {
  const std::size_t n = result.params.size();
  ModeStatistics st;
  st.mode = mode;
  st.successes = a.successes;
  st.success_rate = a.successes / trials;
  st.local_minima = a.local_minima;
  st.accepted = a.accepted;
  st.rejections = a.rejections;
  const double k = std::max(1, a.successes);
  const double nan = std::nan("");
  st.efficiency = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double rms = a.successes > 0 ? std::sqrt(a.sum_error2[i] / k) : nan;
    st.rms_error_rad.push_back(rms);
    const double ratio = rms / result.bound_rad[i];
    if (ratio > st.efficiency || !std::isfinite(ratio)) {
      st.efficiency = ratio;
      st.efficiency_param = result.params[i];
    }
  }
  st.max_error_rad = a.max_error;
  st.median_solve_ms = median(a.times_ms);
  double sum = 0;
  for (double t : a.times_ms) sum += t;
  st.mean_solve_ms = sum / trials;
  st.median_iterations = median(a.iterations);
  st.mean_starts = a.starts / trials;
  for (std::size_t d = 0; d < nd; ++d) {
    st.task_rms.ground_m.push_back(a.successes > 0 ? std::sqrt(a.ground_error2[d] / k) : nan);
  }
  for (std::size_t i = 0; i < n; ++i) st.rms_error_all_rad.push_back(std::sqrt(a.all_error2[i] / trials));
  for (std::size_t d = 0; d < nd; ++d)
    st.task_rms_all.ground_m.push_back(std::sqrt(a.all_ground2[d] / trials));
  st.task_rms_all.torso_roll_rad = std::sqrt(a.all_roll2 / trials);
  st.task_rms_all.torso_pitch_rad = std::sqrt(a.all_pitch2 / trials);
  st.task_rms.torso_roll_rad = a.successes > 0 ? std::sqrt(a.torso_roll2 / k) : nan;
  st.task_rms.torso_pitch_rad = a.successes > 0 ? std::sqrt(a.torso_pitch2 / k) : nan;
  return st;
}

}  // namespace

BenchmarkResult run_accuracy_benchmark(const calibration::CalibrationSetup& setup,
                                       const calibration::CalibrationSettings& base,
                                       const std::vector<CalibrationPose>& poses, const BenchmarkOptions& o,
                                       const TrialProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  check_options(o, poses);

  // The estimator's sigmas are the simulated noise.
  calibration::CalibrationSettings settings = base;
  settings.corner_sigma_px = o.noise_px;
  settings.inertial_sigma_rad = o.inertial_noise_rad;
  settings.loop_position_sigma_m = o.template_position_m;
  settings.loop_rotation_sigma_rad = o.template_rotation_rad;
  settings.joint_sigma_rad = o.joint_noise_rad;

  BenchmarkResult result;
  result.options = o;
  result.poses = static_cast<int>(poses.size());
  result.params = enabled_params(settings.enabled);
  result.machine_cpus = std::thread::hardware_concurrency();
  const std::size_t n = result.params.size();
  const std::size_t nd = o.task_distances_m.size();
  const std::vector<calibration::SyntheticPose> synthetic = synthetic_poses(poses);

  const BacklashSides sides =
      backlash_sides(setup, settings.feet, poses, o.approach, o.approach_offset, o.working,
                     o.dead_band_rad >= 0 ? o.dead_band_rad : 2.0 * o.backlash_rad);

  std::vector<Accumulator> acc(o.modes.size(), Accumulator(n, nd));
  BoundSums sums;
  sums.variance.assign(n, 0.0);
  sums.ground_variance.assign(nd, 0.0);

  std::mt19937 master(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < o.trials; ++trial) {
    const unsigned offsets_seed = master();
    std::mt19937 rng(master());
    const ParamVector hidden = calibration::random_offsets(settings.enabled, o.init_error_rad, offsets_seed);
    ParamVector truth = hidden;  // what the estimate should reach: the working stance's backlash included
    for (int j = 0; j < kApproachJoints; ++j) {
      const int p = approach_joint_params()[static_cast<std::size_t>(j)];
      if (settings.enabled[p]) truth[p] += o.backlash_rad * sides.working[static_cast<std::size_t>(j)];
    }
    const calibration::SampleSet samples =
        simulate_samples(setup, settings, synthetic, sides, o, hidden, truth, rng, normal);
    const Eigen::MatrixXd covariance =
        bound_at_truth(setup, settings, synthetic, o, result.params, result.poses, truth, sums);

    const double truth_cost = calibration::objective(setup, samples, settings, truth);
    for (std::size_t m = 0; m < o.modes.size(); ++m) {
      solve_and_score(setup, samples, settings, o.modes[m], o, result.params, truth, truth_cost, covariance,
                      acc[m]);
    }
    if (progress) {
      std::ostringstream status;
      for (std::size_t m = 0; m < o.modes.size(); ++m) {
        status << (m ? ", " : "") << calibration::name_of(o.modes[m]) << " " << acc[m].successes << "/"
               << trial + 1 << " reached the true minimum";
      }
      progress(trial + 1, o.trials, status.str());
    }
  }

  const double trials = o.trials;
  for (std::size_t i = 0; i < n; ++i) result.bound_rad.push_back(std::sqrt(sums.variance[i] / trials));
  for (std::size_t d = 0; d < nd; ++d)
    result.task_bound.ground_m.push_back(std::sqrt(sums.ground_variance[d] / trials));
  result.task_bound.torso_roll_rad = std::sqrt(sums.torso_roll_variance / trials);
  result.task_bound.torso_pitch_rad = std::sqrt(sums.torso_pitch_variance / trials);
  for (std::size_t m = 0; m < o.modes.size(); ++m)
    result.modes.push_back(mode_statistics(acc[m], o.modes[m], trials, result, nd));
  result.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

namespace {

nlohmann::json per_param(const BenchmarkResult& r, const std::vector<double>& values_rad) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    out[calibration::kParamNames[r.params[i]]] = finite_or_null(util::rad_to_deg(values_rad[i]));
  }
  return out;
}

nlohmann::json per_distance_mm(const std::vector<double>& distances_m, const std::vector<double>& values_m) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t d = 0; d < distances_m.size(); ++d) {
    out[distance_key(distances_m[d])] = finite_or_null(values_m[d] * 1e3);
  }
  return out;
}

nlohmann::json torso_deg(const TaskFigures& f) {
  return nlohmann::json{{"roll", finite_or_null(util::rad_to_deg(f.torso_roll_rad))},
                        {"pitch", finite_or_null(util::rad_to_deg(f.torso_pitch_rad))}};
}

nlohmann::json mode_json(const BenchmarkResult& r, const ModeStatistics& m) {
  const std::vector<double>& distances = r.options.task_distances_m;
  nlohmann::json out;
  out["diff"] = calibration::name_of(m.mode);
  out["success_rate"] = m.success_rate;
  out["successes"] = m.successes;
  out["local_minima"] = m.local_minima;
  out["verdict_accepted"] = m.accepted;
  out["verdict_rejections"] = m.rejections;
  out["rms_error_deg"] = per_param(r, m.rms_error_rad);
  out["max_abs_error_deg"] = per_param(r, m.max_error_rad);
  out["efficiency"] = finite_or_null(m.efficiency);
  out["efficiency_parameter"] = m.efficiency_param >= 0 ? calibration::kParamNames[m.efficiency_param] : "";
  out["median_solve_ms"] = m.median_solve_ms;
  out["mean_solve_ms"] = m.mean_solve_ms;
  out["median_iterations"] = m.median_iterations;
  out["mean_starts"] = m.mean_starts;
  out["ground_error_mm"] = per_distance_mm(distances, m.task_rms.ground_m);
  nlohmann::json ratio = nlohmann::json::object();
  for (std::size_t d = 0; d < distances.size(); ++d) {
    ratio[distance_key(distances[d])] = finite_or_null(m.task_rms.ground_m[d] / r.task_bound.ground_m[d]);
  }
  out["ground_error_to_bound"] = ratio;
  out["torso_error_deg"] = torso_deg(m.task_rms);
  out["all_trials"] = {{"rms_error_deg", per_param(r, m.rms_error_all_rad)},
                       {"ground_error_mm", per_distance_mm(distances, m.task_rms_all.ground_m)},
                       {"torso_error_deg", torso_deg(m.task_rms_all)}};
  return out;
}

// Every mode under "by_diff", and numeric against automatic derivatives when both ran.
void add_modes_compared(const BenchmarkResult& r, nlohmann::json& j) {
  nlohmann::json by = nlohmann::json::object();
  for (const auto& m : r.modes) by[calibration::name_of(m.mode)] = mode_json(r, m);
  j["by_diff"] = by;
  const ModeStatistics* a = nullptr;
  const ModeStatistics* nm = nullptr;
  for (const auto& m : r.modes) {
    if (m.mode == calibration::DiffMode::kAutomatic) a = &m;
    if (m.mode == calibration::DiffMode::kNumericCentral) nm = &m;
  }
  if (a && nm) {
    j["numeric_over_auto_median_time"] = nm->median_solve_ms / a->median_solve_ms;
    double worst = 0;
    for (std::size_t i = 0; i < r.params.size(); ++i) {
      worst = std::max(worst, a->rms_error_rad[i] / nm->rms_error_rad[i]);
    }
    j["auto_over_numeric_worst_rms_ratio"] = finite_or_null(worst);
  }
}

}  // namespace

std::string benchmark_json(const BenchmarkResult& r, const std::string& poses_file) {
  const BenchmarkOptions& o = r.options;
  nlohmann::json j;
  j["format"] = "naoloop-accuracy-benchmark";
  j["poses_file"] = poses_file;
  j["poses"] = r.poses;
  j["trials"] = o.trials;
  j["seed"] = o.seed;
  j["noise_px"] = o.noise_px;
  j["init_error_deg"] = util::rad_to_deg(o.init_error_rad);
  j["joint_noise_deg"] = util::rad_to_deg(o.joint_noise_rad);
  j["inertial_noise_deg"] = util::rad_to_deg(o.inertial_noise_rad);
  j["template_noise_mm"] = o.template_position_m * 1e3;
  j["template_noise_deg"] = util::rad_to_deg(o.template_rotation_rad);
  j["backlash_deg"] = util::rad_to_deg(o.backlash_rad);
  j["approach"] = name_of(o.approach);
  j["estimator"] = o.joint_noise_rad > 0
                       ? "calibrate(): robust solve, then generalised least squares for encoder noise"
                       : "calibrate(): robust solve (exact joint readings)";
  j["success_criterion"] = "every parameter within max(" +
                           std::to_string(util::rad_to_deg(o.success_abs_rad)).substr(0, 4) + " deg, " +
                           std::to_string(static_cast<int>(o.success_bounds)) + " x its bound) of the truth";
  nlohmann::json names = nlohmann::json::array();
  for (int p : r.params) names.push_back(calibration::kParamNames[p]);
  j["parameters"] = names;
  j["crlb_deg"] = per_param(r, r.bound_rad);
  j["ground_bound_mm"] = per_distance_mm(o.task_distances_m, r.task_bound.ground_m);
  j["torso_bound_deg"] = torso_deg(r.task_bound);
  // The first mode's figures at the top level, every mode under "by_diff".
  const nlohmann::json first = mode_json(r, r.modes.front());
  for (auto it = first.begin(); it != first.end(); ++it) j[it.key()] = it.value();
  if (r.modes.size() > 1) add_modes_compared(r, j);
  j["machine_cpus"] = r.machine_cpus;
  j["total_time_s"] = r.total_time_s;
  return j.dump(2);
}

}  // namespace naoloop::pose_planning
