#include "calibration/pose_planning/pose_planner.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"
#include "platform/util/config_dir.h"
#include "platform/util/format.h"

namespace naoloop::pose_planning {
namespace {

constexpr double kDeg = util::kRadPerDeg;
using calibration::kNumParams;

// --- settings file -------------------------------------------------------------------------------

// A list of numbers in `unit` (e.g. kDeg), or `fallback` when absent.
std::vector<double> numbers(const config::Fields& f, const std::string& key,
                            const std::vector<double>& fallback, double unit, const config::Range& range) {
  if (!f.has(key)) return fallback;
  std::vector<double> out = f.numbers(key, 1, 1000, range);
  for (double& x : out) x *= unit;
  return out;
}

double number(const config::Fields& f, const std::string& key, double fallback, double unit,
              const config::Range& range) {
  return f.has(key) ? f.number(key, range) * unit : fallback;
}

StanceOffset stance_offset(const std::optional<config::Fields>& f, const StanceOffset& fallback) {
  if (!f) return fallback;
  f->allow_only({"torso_roll_deg", "torso_pitch_deg", "hip_height_mm", "head_yaw_deg", "head_pitch_deg"});
  const config::Range angle = config::Range::closed(-180.0, 180.0);
  StanceOffset o;
  o.torso_roll_rad = number(*f, "torso_roll_deg", fallback.torso_roll_rad, kDeg, angle);
  o.torso_pitch_rad = number(*f, "torso_pitch_deg", fallback.torso_pitch_rad, kDeg, angle);
  o.hip_height_m =
      number(*f, "hip_height_mm", fallback.hip_height_m, 1e-3, config::Range::closed(-1000.0, 1000.0));
  o.head_yaw_rad = number(*f, "head_yaw_deg", fallback.head_yaw_rad, kDeg, angle);
  o.head_pitch_rad = number(*f, "head_pitch_deg", fallback.head_pitch_rad, kDeg, angle);
  return o;
}

std::vector<double> range_deg(double from, double to, double step) {
  std::vector<double> out;
  for (double x = from; x <= to + 1e-9; x += step) out.push_back(x * kDeg);
  return out;
}

// --- poses ---------------------------------------------------------------------------------------

double scaled2(double value, double scale) { return scale > 0 ? (value / scale) * (value / scale) : 0.0; }

double stance_distance2(const kinematics::StancePose& a, const kinematics::StancePose& b,
                        const StanceOffset& scale) {
  return scaled2(a.torso_roll_rad - b.torso_roll_rad, scale.torso_roll_rad) +
         scaled2(a.torso_pitch_rad - b.torso_pitch_rad, scale.torso_pitch_rad) +
         scaled2(a.hip_height_m - b.hip_height_m, scale.hip_height_m) +
         scaled2(a.head_yaw_rad - b.head_yaw_rad, scale.head_yaw_rad) +
         scaled2(a.head_pitch_rad - b.head_pitch_rad, scale.head_pitch_rad);
}

// --- selection -----------------------------------------------------------------------------------

class Selector {
 public:
  Selector(const std::vector<Candidate>& candidates, const PlannerSettings& planner,
           const Eigen::MatrixXd& task_weight, int n)
      : candidates_(candidates), planner_(planner), task_weight_(task_weight), n_(n) {
    prior_ = Eigen::MatrixXd::Identity(n, n) / (planner.prior_std_rad * planner.prior_std_rad);
  }

  double value(const std::vector<int>& set) const {
    Eigen::MatrixXd a = prior_;
    double distance = 0;
    for (int c : set) {
      a += candidates_[static_cast<std::size_t>(c)].information;
      distance += candidates_[static_cast<std::size_t>(c)].distance2;
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(a);
    double score;
    if (planner_.criterion == Criterion::kDOptimal) {
      score = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
    } else if (planner_.criterion == Criterion::kAOptimal) {
      score = -std::log(llt.solve(Eigen::MatrixXd::Identity(n_, n_)).trace());
    } else if (planner_.criterion == Criterion::kSolveStd) {
      score = -std::log(predicted_solve_variance(set));
    } else {
      score = -std::log((llt.solve(task_weight_)).trace());
    }
    return score - planner_.proximity_weight * distance;
  }

  // The largest variance calibrate() will report for `set` (weights as independent residuals,
  // scaled by the expected reduced chi^2 with encoder noise), with the prior for ranking.
  double predicted_solve_variance(const std::vector<int>& set) const {
    Eigen::MatrixXd a = prior_, b = Eigen::MatrixXd::Zero(n_, n_);
    double trace = 0;
    int rows = 0;
    for (int c : set) {
      const Candidate& cand = candidates_[static_cast<std::size_t>(c)];
      a += cand.raw_information;
      b += cand.raw_noise_information;
      trace += cand.noise_trace;
      rows += cand.rows;
    }
    const Eigen::MatrixXd covariance = a.llt().solve(Eigen::MatrixXd::Identity(n_, n_));
    const double chi2 = rows > n_ ? (trace - (covariance * b).trace()) / (rows - n_) : 1.0;
    return std::max(1.0, chi2) * covariance.diagonal().maxCoeff();
  }

  // The best candidate to add to `set` (not already in it), or -1.
  int best_addition(const std::vector<int>& set, double* best_value) const {
    int best = -1;
    *best_value = -std::numeric_limits<double>::infinity();
    std::vector<int> trial = set;
    trial.push_back(-1);
    for (int c = 0; c < static_cast<int>(candidates_.size()); ++c) {
      if (std::find(set.begin(), set.end(), c) != set.end()) continue;
      trial.back() = c;
      const double v = value(trial);
      if (v > *best_value) {
        *best_value = v;
        best = c;
      }
    }
    return best;
  }

  // Fedorov exchange: swap members for candidates while the value improves.
  double exchange(std::vector<int>& set, int max_passes) const {
    double current = value(set);
    for (int pass = 0; pass < max_passes; ++pass) {
      bool improved = false;
      for (std::size_t i = 0; i < set.size(); ++i) {
        std::vector<int> trial = set;
        for (int c = 0; c < static_cast<int>(candidates_.size()); ++c) {
          if (std::find(set.begin(), set.end(), c) != set.end()) continue;
          trial[i] = c;
          const double v = value(trial);
          if (v > current + 1e-9) {
            current = v;
            set[i] = c;
            improved = true;
          }
        }
      }
      if (!improved) break;
    }
    return current;
  }

 private:
  const std::vector<Candidate>& candidates_;
  const PlannerSettings& planner_;
  const Eigen::MatrixXd& task_weight_;
  int n_;
  Eigen::MatrixXd prior_;
};

}  // namespace

Criterion criterion_from_name(const std::string& name) {
  if (name == "d-optimal") return Criterion::kDOptimal;
  if (name == "a-optimal") return Criterion::kAOptimal;
  if (name == "solve-std") return Criterion::kSolveStd;
  if (name == "task") return Criterion::kTask;
  throw std::invalid_argument("unknown criterion '" + name + "' (d-optimal | a-optimal | solve-std | task)");
}

const char* name_of(Criterion criterion) {
  switch (criterion) {
    case Criterion::kDOptimal:
      return "d-optimal";
    case Criterion::kAOptimal:
      return "a-optimal";
    case Criterion::kSolveStd:
      return "solve-std";
    case Criterion::kTask:
      return "task";
  }
  return "?";
}

PlannerSettings PlannerSettings::defaults() {
  PlannerSettings s;
  s.torso_roll_rad = range_deg(-10, 10, 2.5);
  s.torso_pitch_rad = range_deg(-10, 35, 5);
  s.hip_height_m = {0.19, 0.21, 0.23};
  s.cameras = {"bottom", "top"};
  s.head_yaw_offset_rad = {-8 * kDeg, 0.0, 8 * kDeg};
  s.head_pitch_offset_rad = {-4 * kDeg, 0.0, 4 * kDeg};
  s.margin_px = 8.0;
  s.working = kinematics::StancePose{};
  s.working.hip_height_m = 0.22;
  s.distance_scale = StanceOffset{10 * kDeg, 10 * kDeg, 0.02, 30 * kDeg, 30 * kDeg};
  s.proximity_weight = 0.05;
  s.approach_offset = StanceOffset{2 * kDeg, 2 * kDeg, 0.01, 2 * kDeg, 2 * kDeg};
  s.require_fixed_approach = true;
  s.min_approach_move_rad = 0.5 * kDeg;
  s.criterion = Criterion::kDOptimal;
  s.max_poses = 8;
  s.prior_std_rad = 3.75 * kDeg;
  s.joint_noise_rad = 0.025 * kDeg;
  s.rank_tolerance = 1e-9;
  s.max_exchange_passes = 30;
  s.task_distances_m = {1.0, 3.0};
  s.max_condition_number = 1e4;
  s.max_ground_bound_m = {0.0025, 0.025};
  s.max_torso_bound_rad = 0.15 * kDeg;
  s.verdict_std_margin = 0.0;
  return s;
}

PlannerSettings load_planner_settings(const std::string& path) {
  using config::Range;
  const config::YamlFile file = config::YamlFile::load(path);
  PlannerSettings s = PlannerSettings::defaults();
  if (file.empty()) return s;
  const config::Fields root = file.root();
  root.allow_only({"candidates", "working", "distance_scale", "proximity_weight", "approach", "selection"});
  const Range angle_deg = Range::closed(-180.0, 180.0);
  if (const auto c = root.optional_map("candidates")) {
    c->allow_only({"torso_roll_deg", "torso_pitch_deg", "hip_height_mm", "cameras", "head_yaw_offsets_deg",
                   "head_pitch_offsets_deg", "margin_px"});
    s.torso_roll_rad = numbers(*c, "torso_roll_deg", s.torso_roll_rad, kDeg, angle_deg);
    s.torso_pitch_rad = numbers(*c, "torso_pitch_deg", s.torso_pitch_rad, kDeg, angle_deg);
    s.hip_height_m = numbers(*c, "hip_height_mm", s.hip_height_m, 1e-3, Range::positive(1000.0));
    s.head_yaw_offset_rad = numbers(*c, "head_yaw_offsets_deg", s.head_yaw_offset_rad, kDeg, angle_deg);
    s.head_pitch_offset_rad = numbers(*c, "head_pitch_offsets_deg", s.head_pitch_offset_rad, kDeg, angle_deg);
    s.margin_px = c->number_or("margin_px", s.margin_px, Range::closed(0.0, 1000.0));
    if (c->has("cameras")) s.cameras = c->texts("cameras", 1, 2, {"top", "bottom"});
  }
  if (const auto w = root.optional_map("working")) {
    const StanceOffset o = stance_offset(w, StanceOffset{0, 0, s.working.hip_height_m, 0, 0});
    s.working.torso_roll_rad = o.torso_roll_rad;
    s.working.torso_pitch_rad = o.torso_pitch_rad;
    s.working.hip_height_m = o.hip_height_m;
    s.working.head_yaw_rad = o.head_yaw_rad;
    s.working.head_pitch_rad = o.head_pitch_rad;
  }
  s.distance_scale = stance_offset(root.optional_map("distance_scale"), s.distance_scale);
  s.proximity_weight = root.number_or("proximity_weight", s.proximity_weight, Range::closed(0.0, 1e6));
  if (const auto a = root.optional_map("approach")) {
    a->allow_only({"offset", "require_fixed_side", "min_move_deg"});
    s.approach_offset = stance_offset(a->optional_map("offset"), s.approach_offset);
    s.require_fixed_approach = a->flag_or("require_fixed_side", s.require_fixed_approach);
    s.min_approach_move_rad =
        number(*a, "min_move_deg", s.min_approach_move_rad, kDeg, Range::closed(0.0, 90.0));
  }
  if (const auto sel = root.optional_map("selection")) {
    sel->allow_only({"criterion", "max_poses", "prior_std_deg", "joint_noise_deg", "rank_tolerance",
                     "max_exchange_passes", "task_distances_m", "max_condition_number", "max_ground_bound_mm",
                     "max_torso_bound_deg", "verdict_std_margin"});
    if (sel->has("criterion")) {
      s.criterion =
          criterion_from_name(sel->choice("criterion", {"d-optimal", "a-optimal", "solve-std", "task"}));
    }
    s.max_poses = sel->integer_or("max_poses", s.max_poses, 1, 1000);
    s.prior_std_rad = number(*sel, "prior_std_deg", s.prior_std_rad, kDeg, Range::positive(180.0));
    s.joint_noise_rad = number(*sel, "joint_noise_deg", s.joint_noise_rad, kDeg, Range::closed(0.0, 90.0));
    s.rank_tolerance = sel->number_or("rank_tolerance", s.rank_tolerance, Range::positive(1.0));
    s.max_exchange_passes = sel->integer_or("max_exchange_passes", s.max_exchange_passes, 0, 100000);
    s.task_distances_m = numbers(*sel, "task_distances_m", s.task_distances_m, 1.0, Range::positive(100.0));
    s.max_condition_number =
        sel->number_or("max_condition_number", s.max_condition_number, Range::positive());
    s.max_ground_bound_m =
        numbers(*sel, "max_ground_bound_mm", s.max_ground_bound_m, 1e-3, Range::at_least(0.0));
    s.max_torso_bound_rad =
        number(*sel, "max_torso_bound_deg", s.max_torso_bound_rad, kDeg, Range::closed(0.0, 90.0));
    s.verdict_std_margin =
        sel->number_or("verdict_std_margin", s.verdict_std_margin, Range::closed(0.0, 1.0));
    if (!s.max_ground_bound_m.empty() && s.max_ground_bound_m.size() != s.task_distances_m.size()) {
      throw sel->error("max_ground_bound_mm", "needs one value per task distance (task_distances_m)");
    }
  }
  return s;
}

std::string default_planner_settings_file() { return util::config_path("calibration/planner.yaml"); }

const std::array<int, kApproachJoints>& approach_joint_params() {
  static const std::array<int, kApproachJoints> params = {
      calibration::kHipYawPitch, calibration::kLHipRoll,    calibration::kLHipPitch,
      calibration::kLKneePitch,  calibration::kLAnklePitch, calibration::kLAnkleRoll,
      calibration::kRHipRoll,    calibration::kRHipPitch,   calibration::kRKneePitch,
      calibration::kRAnklePitch, calibration::kRAnkleRoll,  calibration::kHeadYaw,
      calibration::kHeadPitch};
  return params;
}

CalibrationPose approach_pose(const CalibrationPose& pose, const StanceOffset& offset) {
  CalibrationPose out = pose;
  out.stance.torso_roll_rad += offset.torso_roll_rad;
  out.stance.torso_pitch_rad += offset.torso_pitch_rad;
  out.stance.hip_height_m += offset.hip_height_m;
  out.stance.head_yaw_rad += offset.head_yaw_rad;
  out.stance.head_pitch_rad += offset.head_pitch_rad;
  return out;
}

std::array<double, kApproachJoints> pose_joint_angles(const calibration::CalibrationSetup& setup,
                                                      const kinematics::FeetPlacement& feet,
                                                      const CalibrationPose& pose) {
  const kinematics::StanceSolution s = kinematics::solve_stance(setup.model, feet, pose.stance);
  std::array<double, kApproachJoints> out{};
  out[0] = s.left_leg_rad[0];
  for (int i = 1; i < 6; ++i) {
    out[static_cast<std::size_t>(i)] = s.left_leg_rad[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(5 + i)] = s.right_leg_rad[static_cast<std::size_t>(i)];
  }
  out[11] = s.head_rad[0];
  out[12] = s.head_rad[1];
  return out;
}

ApproachSigns move_signs(const std::array<double, kApproachJoints>& from,
                         const std::array<double, kApproachJoints>& to, double min_move_rad) {
  ApproachSigns s{};
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double d = to[j] - from[j];
    s[j] = std::abs(d) < min_move_rad ? 0 : (d > 0 ? 1 : -1);
  }
  return s;
}

Approach approach_from_name(const std::string& name) {
  if (name == "fixed") return Approach::kFixed;
  if (name == "direct") return Approach::kDirect;
  throw std::invalid_argument("unknown approach '" + name + "' (fixed | direct)");
}

const char* name_of(Approach approach) { return approach == Approach::kFixed ? "fixed" : "direct"; }

BacklashSides backlash_sides(const calibration::CalibrationSetup& setup,
                             const kinematics::FeetPlacement& feet, const std::vector<CalibrationPose>& poses,
                             Approach approach, const StanceOffset& approach_offset,
                             const kinematics::StancePose& working_stance, double dead_band_rad) {
  auto keep_unless_moved = [](const ApproachSigns& side, const ApproachSigns& move) {
    ApproachSigns out = side;
    for (std::size_t j = 0; j < out.size(); ++j) {
      if (move[j] != 0) out[j] = move[j];
    }
    return out;
  };
  CalibrationPose working;
  working.stance = working_stance;
  const auto working_angles = pose_joint_angles(setup, feet, working);
  ApproachSigns all_up{};
  all_up.fill(1);
  BacklashSides out;
  out.working = keep_unless_moved(
      all_up, move_signs(pose_joint_angles(setup, feet, approach_pose(working, approach_offset)),
                         working_angles, dead_band_rad));
  ApproachSigns side = out.working;
  auto at = working_angles;
  for (const CalibrationPose& pose : poses) {
    const auto target = pose_joint_angles(setup, feet, pose);
    if (approach == Approach::kFixed) {
      const auto before = pose_joint_angles(setup, feet, approach_pose(pose, approach_offset));
      side = keep_unless_moved(side, move_signs(at, before, dead_band_rad));
      side = keep_unless_moved(side, move_signs(before, target, dead_band_rad));
    } else {
      side = keep_unless_moved(side, move_signs(at, target, dead_band_rad));
    }
    out.poses.push_back(side);
    at = target;
  }
  return out;
}

std::array<double, 2> centre_marker_head_angles(const calibration::CalibrationSetup& setup,
                                                const kinematics::FeetPlacement& feet,
                                                const kinematics::StancePose& stance,
                                                const std::string& camera) {
  const kinematics::StanceSolution s = kinematics::solve_stance(setup.model, feet, stance);
  const kinematics::CameraId cam = kinematics::camera_from_name(camera);
  const Eigen::Vector3d target = setup.board.center_in_feet_m;
  const auto yaw_limits = setup.model.limits_rad("HeadYaw");
  const auto pitch_limits = setup.model.limits_rad("HeadPitch");
  // Offset of the target from the principal point in normalised coordinates (through the axis
  // direction, defined also when the target is far off the image).
  auto offset = [&](const std::array<double, 2>& head) {
    const kinematics::Transformd optical =
        s.torso_in_feet * setup.model.optical_in_torso(cam, head.data(), static_cast<const double*>(nullptr));
    const Eigen::Vector3d p = optical.inverse() * target;
    return Eigen::Vector2d(std::atan2(p.x(), p.z()), std::atan2(p.y(), p.z()));
  };
  std::array<double, 2> head = {0.0, 0.0};
  for (int iteration = 0; iteration < 10; ++iteration) {
    const Eigen::Vector2d f = offset(head);
    if (f.norm() < 1e-7) break;
    Eigen::Matrix2d jac;
    for (int k = 0; k < 2; ++k) {
      std::array<double, 2> hp = head, hm = head;
      hp[static_cast<std::size_t>(k)] += 1e-6;
      hm[static_cast<std::size_t>(k)] -= 1e-6;
      jac.col(k) = (offset(hp) - offset(hm)) / 2e-6;
    }
    const Eigen::Vector2d step = jac.fullPivLu().solve(-f);
    if (!step.allFinite()) break;
    head[0] = std::clamp(head[0] + step(0), yaw_limits[0], yaw_limits[1]);
    head[1] = std::clamp(head[1] + step(1), pitch_limits[0], pitch_limits[1]);
  }
  return head;
}

namespace {

// --- plan_poses(), phase by phase ----------------------------------------------------------------

constexpr double kHeadStepsPerDeg = 10.0;  // planned head angles are rounded to 0.1 deg
constexpr std::size_t kHeadYawJoint = 11;  // in approach_joint_params() order
constexpr std::size_t kHeadPitchJoint = 12;

double round_to_head_resolution(double angle_rad) {
  return util::deg_to_rad(std::round(util::rad_to_deg(angle_rad) * kHeadStepsPerDeg) / kHeadStepsPerDeg);
}

// The working configuration reached from its approach pose: its joint angles and the side each
// joint takes.
struct WorkingSides {
  std::array<double, kApproachJoints> angles{};
  ApproachSigns signs{};
};

WorkingSides working_sides(const calibration::CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                           const PlannerSettings& planner) {
  CalibrationPose working;
  working.stance = planner.working;
  working.camera = "top";
  WorkingSides out;
  out.angles = pose_joint_angles(setup, feet, working);
  out.signs = move_signs(pose_joint_angles(setup, feet, approach_pose(working, planner.approach_offset)),
                         out.angles, planner.min_approach_move_rad);
  return out;
}

// With require_fixed_approach: every joint the approach moves in the working configuration moves
// the same way here; a joint it does not move stays within half the dead band of its working angle.
bool on_fixed_side(const ApproachSigns& signs, const std::array<double, kApproachJoints>& angles,
                   const WorkingSides& working, double dead_band_rad) {
  for (std::size_t j = 0; j < signs.size(); ++j) {
    if (working.signs[j] != 0) {
      if (signs[j] != working.signs[j]) return false;
    } else if (!(signs[j] == 0 && std::abs(angles[j] - working.angles[j]) <= 0.5 * dead_band_rad)) {
      return false;
    }
  }
  return true;
}

struct CandidatePoses {
  std::vector<CalibrationPose> poses;
  std::vector<double> distances2;  // to the working configuration
};

// The candidates of one stance of the grid: each camera and head offset around the head angles
// centring the marker, within limits, with the marker in view, from the fixed side.
void add_stance_candidates(const calibration::CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                           const PlannerSettings& planner, const WorkingSides& working,
                           const kinematics::StancePose& stance, PosePlan& plan, CandidatePoses& kept) {
  const auto yaw_limits = setup.model.limits_rad("HeadYaw");
  const auto pitch_limits = setup.model.limits_rad("HeadPitch");
  std::array<double, kApproachJoints> approach_angles{};
  try {
    CalibrationPose probe;
    probe.stance = stance;
    approach_angles = pose_joint_angles(setup, feet, approach_pose(probe, planner.approach_offset));
    const kinematics::StanceSolution a =
        kinematics::solve_stance(setup.model, feet, approach_pose(probe, planner.approach_offset).stance);
    if (!a.within_limits()) return;
  } catch (const std::exception&) {
    return;
  }
  for (const std::string& camera : planner.cameras) {
    std::array<double, 2> centre{};
    try {
      centre = centre_marker_head_angles(setup, feet, stance, camera);
    } catch (const std::exception&) {
      continue;
    }
    for (double dyaw : planner.head_yaw_offset_rad) {
      for (double dpitch : planner.head_pitch_offset_rad) {
        CalibrationPose pose;
        pose.camera = camera;
        pose.stance = stance;
        pose.stance.head_yaw_rad = round_to_head_resolution(centre[0] + dyaw);
        pose.stance.head_pitch_rad = round_to_head_resolution(centre[1] + dpitch);
        const CalibrationPose before = approach_pose(pose, planner.approach_offset);
        if (before.stance.head_yaw_rad < yaw_limits[0] || before.stance.head_yaw_rad > yaw_limits[1] ||
            before.stance.head_pitch_rad < pitch_limits[0] ||
            before.stance.head_pitch_rad > pitch_limits[1]) {
          continue;
        }
        const PlannedPose planned = plan_pose(setup, feet, pose, planner.margin_px);
        if (!planned.usable()) continue;
        ++plan.candidates_reachable;
        const std::array<double, kApproachJoints> angles = pose_joint_angles(setup, feet, pose);
        approach_angles[kHeadYawJoint] = before.stance.head_yaw_rad;
        approach_angles[kHeadPitchJoint] = before.stance.head_pitch_rad;
        const ApproachSigns signs = move_signs(approach_angles, angles, planner.min_approach_move_rad);
        if (planner.require_fixed_approach &&
            !on_fixed_side(signs, angles, working, planner.min_approach_move_rad)) {
          continue;
        }
        kept.poses.push_back(pose);
        kept.distances2.push_back(stance_distance2(pose.stance, planner.working, planner.distance_scale));
      }
    }
  }
}

// Candidates: every stance of the grid; counts go to the plan.
CandidatePoses candidate_poses(const calibration::CalibrationSetup& setup,
                               const kinematics::FeetPlacement& feet, const PlannerSettings& planner,
                               const WorkingSides& working, PosePlan& plan) {
  CandidatePoses kept;
  const int per_stance = static_cast<int>(planner.cameras.size() * planner.head_yaw_offset_rad.size() *
                                          planner.head_pitch_offset_rad.size());
  for (double roll : planner.torso_roll_rad) {
    for (double pitch : planner.torso_pitch_rad) {
      for (double hip : planner.hip_height_m) {
        kinematics::StancePose stance;
        stance.torso_roll_rad = roll;
        stance.torso_pitch_rad = pitch;
        stance.hip_height_m = hip;
        plan.candidates_total += per_stance;
        add_stance_candidates(setup, feet, planner, working, stance, plan, kept);
      }
    }
  }
  plan.candidates_fixed_side = static_cast<int>(kept.poses.size());
  return kept;
}

// Information of each candidate (one Jacobian evaluation for all of them).
std::vector<Candidate> candidate_information(const calibration::CalibrationSetup& setup,
                                             const calibration::CalibrationSettings& settings,
                                             const PlannerSettings& planner, const std::vector<int>& params,
                                             const CandidatePoses& kept) {
  const int n = static_cast<int>(params.size());
  const calibration::SampleSet samples = nominal_samples(setup, settings, kept.poses);
  const calibration::ResidualJacobian jacobian =
      calibration::residual_jacobian(setup, samples, settings, calibration::ParamVector{});
  const Eigen::MatrixXd whitened = whitened_jacobian(jacobian, params, planner.joint_noise_rad);
  const double q2 = planner.joint_noise_rad * planner.joint_noise_rad;
  std::vector<Candidate> out;
  std::size_t row = 0;
  for (std::size_t c = 0; c < kept.poses.size(); ++c) {
    const std::string& id = samples.samples[c].id;
    std::size_t end = row;
    while (end < jacobian.row_labels.size() &&
           jacobian.row_labels[end].compare(0, id.size() + 1, id + "/") == 0) {
      ++end;
    }
    if (end == row) throw std::logic_error("plan_poses: no Jacobian rows for candidate " + id);
    Candidate cand;
    cand.pose = kept.poses[c];
    cand.distance2 = kept.distances2[c];
    const auto first = static_cast<Eigen::Index>(row);
    const auto count = static_cast<Eigen::Index>(end - row);
    cand.jacobian = whitened.middleRows(first, count);
    cand.information = cand.jacobian.transpose() * cand.jacobian;
    Eigen::MatrixXd raw(count, n), jq(count, kApproachJoints);
    for (int k = 0; k < n; ++k)
      raw.col(k) = jacobian.jacobian.block(first, params[static_cast<std::size_t>(k)], count, 1);
    for (int k = 0; k < kApproachJoints; ++k) {
      jq.col(k) =
          jacobian.jacobian.block(first, approach_joint_params()[static_cast<std::size_t>(k)], count, 1);
    }
    const Eigen::MatrixXd rq = raw.transpose() * jq;
    cand.raw_information = raw.transpose() * raw;
    cand.raw_noise_information = cand.raw_information + q2 * rq * rq.transpose();
    cand.noise_trace = static_cast<double>(count) + q2 * jq.squaredNorm();
    cand.rows = static_cast<int>(count);
    out.push_back(std::move(cand));
    row = end;
  }
  return out;
}

// Task weight: squared angular errors of the working stance (top camera).
Eigen::MatrixXd task_weight(const TaskSensitivity& sensitivity, const std::vector<int>& params) {
  const int n = static_cast<int>(params.size());
  Eigen::MatrixXd weight = Eigen::MatrixXd::Zero(n, n);
  auto restrict = [&](const ParamRow2& g) {
    Eigen::MatrixXd out(2, n);
    for (int k = 0; k < n; ++k) out.col(k) = g.col(params[static_cast<std::size_t>(k)]);
    return out;
  };
  for (std::size_t d = 0; d < sensitivity.ground.size(); ++d) {
    const Eigen::MatrixXd g = restrict(sensitivity.ground[d]);
    weight += g.transpose() * g / (sensitivity.distances_m[d] * sensitivity.distances_m[d]);
  }
  const Eigen::MatrixXd t = restrict(sensitivity.torso);
  weight += t.transpose() * t;
  return weight;
}

// calibrate()'s std, predicted: (J^T J)^-1 of the sigma-scaled rows, scaled by the expected
// reduced chi^2 = (sum trace(S) - trace((J^T J)^-1 J^T S J)) / (rows - parameters).
void predict_verdict_std(const std::vector<Candidate>& candidates, const std::vector<int>& set, int n,
                         PlanStep& step) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n), b = Eigen::MatrixXd::Zero(n, n);
  double trace = 0;
  int rows = 0;
  for (int c : set) {
    const Candidate& cand = candidates[static_cast<std::size_t>(c)];
    a += cand.raw_information;
    b += cand.raw_noise_information;
    trace += cand.noise_trace;
    rows += cand.rows;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  const double inf = std::numeric_limits<double>::infinity();
  step.verdict_std_rad.assign(static_cast<std::size_t>(n), inf);
  step.expected_reduced_chi2 = inf;
  if (lu.rank() == n && rows > n) {
    const Eigen::MatrixXd covariance = lu.inverse();
    step.expected_reduced_chi2 = (trace - (covariance * b).trace()) / (rows - n);
    const double scale = std::max(1.0, std::sqrt(step.expected_reduced_chi2));
    for (int k = 0; k < n; ++k) {
      step.verdict_std_rad[static_cast<std::size_t>(k)] = scale * std::sqrt(covariance(k, k));
    }
  }
}

bool meets_targets(const PlanStep& step, const PlannerSettings& planner,
                   const calibration::CalibrationSettings& settings) {
  bool met =
      step.observability.full_rank() && step.observability.condition_number <= planner.max_condition_number;
  if (planner.verdict_std_margin > 0) {
    for (double v : step.verdict_std_rad) met = met && v <= planner.verdict_std_margin * settings.max_std_rad;
  }
  for (std::size_t d = 0; d < planner.max_ground_bound_m.size(); ++d) {
    met = met && step.task_bound.ground_m[d] <= planner.max_ground_bound_m[d];
  }
  if (planner.max_torso_bound_rad > 0) {
    met = met && step.task_bound.torso_roll_rad <= planner.max_torso_bound_rad &&
          step.task_bound.torso_pitch_rad <= planner.max_torso_bound_rad;
  }
  return met;
}

// The figures of a chosen set: observability, task bounds, predicted verdict std, targets.
PlanStep evaluate_set(const std::vector<Candidate>& candidates, const std::vector<int>& set, double criterion,
                      const std::vector<int>& params, const TaskSensitivity& sensitivity,
                      const PlannerSettings& planner, const calibration::CalibrationSettings& settings) {
  const int n = static_cast<int>(params.size());
  PlanStep step;
  step.poses = static_cast<int>(set.size());
  step.chosen = set;
  step.criterion = criterion;
  Eigen::MatrixXd j(0, n);
  for (int c : set) {
    const Eigen::MatrixXd& rows = candidates[static_cast<std::size_t>(c)].jacobian;
    Eigen::MatrixXd grown(j.rows() + rows.rows(), n);
    grown << j, rows;
    j = grown;
  }
  step.observability = analyse_jacobian(j, params, step.poses, planner.rank_tolerance);
  if (step.observability.full_rank()) {
    const Eigen::MatrixXd covariance = (j.transpose() * j).inverse();
    step.task_bound = task_bounds(sensitivity, covariance, params);
  } else {
    const double inf = std::numeric_limits<double>::infinity();
    step.task_bound.ground_m.assign(planner.task_distances_m.size(), inf);
    step.task_bound.torso_roll_rad = step.task_bound.torso_pitch_rad = inf;
  }
  predict_verdict_std(candidates, set, n, step);
  step.meets_targets = meets_targets(step, planner, settings);
  return step;
}

// For N = 1 .. max_poses (or exact_poses): the set of N-1 plus the best addition, then exchanges.
void select_sets(const Selector& selector, const TaskSensitivity& sensitivity, const PlannerSettings& planner,
                 const calibration::CalibrationSettings& settings,
                 const std::function<void(const std::string&)>& say, PosePlan& plan) {
  const int n = static_cast<int>(plan.params.size());
  std::vector<int> set;
  const int last = planner.exact_poses > 0 ? planner.exact_poses : planner.max_poses;
  for (int count = 1; count <= last && count <= static_cast<int>(plan.candidates.size()); ++count) {
    double value = 0;
    set.push_back(selector.best_addition(set, &value));
    value = selector.exchange(set, planner.max_exchange_passes);
    const PlanStep step =
        evaluate_set(plan.candidates, set, value, plan.params, sensitivity, planner, settings);
    say("N = " + std::to_string(count) + ": rank " + std::to_string(step.observability.rank) + "/" +
        std::to_string(n) +
        (step.observability.full_rank()
             ? ", condition " + util::format_fixed(step.observability.condition_number, 1)
             : "") +
        ", log det " + util::format_fixed(step.observability.log_det, 2));
    plan.steps.push_back(step);
    if (plan.chosen_step < 0 && step.meets_targets && planner.exact_poses == 0) {
      plan.chosen_step = static_cast<int>(plan.steps.size()) - 1;
    }
  }
  if (planner.exact_poses > 0) {
    plan.chosen_step = static_cast<int>(plan.steps.size()) - 1;
    plan.targets_met = plan.steps.back().meets_targets;
  } else {
    plan.targets_met = plan.chosen_step >= 0;
    if (plan.chosen_step < 0) plan.chosen_step = static_cast<int>(plan.steps.size()) - 1;
  }
}

// Station order: nearest neighbour from the working configuration.
std::vector<CalibrationPose> station_order(const std::vector<Candidate>& candidates,
                                           std::vector<int> remaining, const PlannerSettings& planner) {
  std::vector<CalibrationPose> poses;
  kinematics::StancePose at = planner.working;
  while (!remaining.empty()) {
    auto nearest = std::min_element(remaining.begin(), remaining.end(), [&](int a, int b) {
      return stance_distance2(candidates[static_cast<std::size_t>(a)].pose.stance, at,
                              planner.distance_scale) <
             stance_distance2(candidates[static_cast<std::size_t>(b)].pose.stance, at,
                              planner.distance_scale);
    });
    poses.push_back(candidates[static_cast<std::size_t>(*nearest)].pose);
    at = poses.back().stance;
    remaining.erase(nearest);
  }
  return poses;
}

// Backlash check of the plan in station order: every joint on its working-configuration side.
std::vector<std::string> side_problems(const calibration::CalibrationSetup& setup,
                                       const kinematics::FeetPlacement& feet, const PlannerSettings& planner,
                                       const std::vector<CalibrationPose>& poses) {
  const BacklashSides sides = backlash_sides(setup, feet, poses, Approach::kFixed, planner.approach_offset,
                                             planner.working, planner.min_approach_move_rad);
  std::vector<std::string> problems;
  for (std::size_t k = 0; k < sides.poses.size(); ++k) {
    for (int j = 0; j < kApproachJoints; ++j) {
      if (sides.poses[k][static_cast<std::size_t>(j)] != sides.working[static_cast<std::size_t>(j)]) {
        problems.push_back("pose " + std::to_string(k) + ": " +
                           calibration::kParamNames[approach_joint_params()[static_cast<std::size_t>(j)]] +
                           " on the other side than in the working configuration");
      }
    }
  }
  return problems;
}

}  // namespace

PosePlan plan_poses(const calibration::CalibrationSetup& setup,
                    const calibration::CalibrationSettings& settings, const PlannerSettings& planner,
                    const Progress& progress) {
  auto say = [&](const std::string& text) {
    if (progress) progress(text);
  };
  PosePlan plan;
  plan.params = enabled_params(settings.enabled);
  plan.approach_offset = planner.approach_offset;
  const int n = static_cast<int>(plan.params.size());

  const WorkingSides working = working_sides(setup, settings.feet, planner);
  plan.working_signs = working.signs;
  const CandidatePoses kept = candidate_poses(setup, settings.feet, planner, working, plan);
  say("candidates: " + std::to_string(plan.candidates_total) + " in the grid, " +
      std::to_string(plan.candidates_reachable) + " within limits with the marker in view, " +
      std::to_string(plan.candidates_fixed_side) + " with every joint approached from its fixed side");
  if (kept.poses.empty())
    throw std::invalid_argument("no candidate pose is usable: widen the candidate grid");
  plan.candidates = candidate_information(setup, settings, planner, plan.params, kept);

  const TaskSensitivity sensitivity = task_sensitivity(setup, settings.feet, kinematics::CameraId::kTop,
                                                       calibration::ParamVector{}, planner.task_distances_m);
  const Eigen::MatrixXd weight = task_weight(sensitivity, plan.params);
  const Selector selector(plan.candidates, planner, weight, n);
  select_sets(selector, sensitivity, planner, settings, say, plan);

  plan.poses =
      station_order(plan.candidates, plan.steps[static_cast<std::size_t>(plan.chosen_step)].chosen, planner);
  plan.side_problems = side_problems(setup, settings.feet, planner, plan.poses);
  plan.fixed_side_verified = plan.side_problems.empty();
  return plan;
}

std::string plan_to_yaml(const PosePlan& plan, const PlannerSettings& planner) {
  const PlanStep& step = plan.steps.at(static_cast<std::size_t>(plan.chosen_step));
  const ObservabilityReport& r = step.observability;
  std::ostringstream out;
  out << "# Calibration poses the station commands, one sample each (format: "
         "common/calibration/pose_planning/pose_file.h).\n"
      << "# Planned by `naoloop plan-poses` (config/calibration/planner.yaml, criterion "
      << name_of(planner.criterion) << ") from " << plan.candidates.size() << " candidate poses:\n"
      << "#   " << step.poses << " poses, rank " << r.rank << " of " << r.params.size()
      << " parameters, condition number " << util::format_fixed(r.condition_number, 1) << ", log det(J^T J) "
      << util::format_fixed(r.log_det, 2) << "\n#   Cramer-Rao bounds (deg, noise at the configured sigmas";
  if (planner.joint_noise_rad > 0)
    out << ", encoder noise " << util::format_fixed(util::rad_to_deg(planner.joint_noise_rad), 3) << " deg";
  out << "):\n";
  std::string line = "#    ";
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const std::string item = " " + std::string(calibration::kParamNames[r.params[i]]) + " " +
                             util::format_fixed(util::rad_to_deg(r.bound_rad[i]), 3);
    if (line.size() + item.size() > 110) {
      out << line << "\n";
      line = "#    ";
    }
    line += item;
  }
  out << line << "\n#   working stance, top camera: ground bound";
  for (std::size_t d = 0; d < planner.task_distances_m.size(); ++d) {
    out << " " << util::format_fixed(step.task_bound.ground_m[d] * 1e3, 1) << " mm at "
        << util::format_fixed(planner.task_distances_m[d], 1) << " m"
        << (d + 1 < planner.task_distances_m.size() ? "," : ";");
  }
  out << " torso roll " << util::format_fixed(util::rad_to_deg(step.task_bound.torso_roll_rad), 3)
      << " deg, pitch " << util::format_fixed(util::rad_to_deg(step.task_bound.torso_pitch_rad), 3)
      << " deg\n"
      << "# Backlash: the station reaches every pose from its approach pose (the pose plus the offset "
         "below),\n"
      << "# so each joint moves last in the same direction in every pose as in the working configuration.\n"
      << "approach:\n"
      << "  torso_roll_deg: " << util::format_fixed(util::rad_to_deg(plan.approach_offset.torso_roll_rad), 3)
      << "\n"
      << "  torso_pitch_deg: "
      << util::format_fixed(util::rad_to_deg(plan.approach_offset.torso_pitch_rad), 3) << "\n"
      << "  hip_height_mm: " << util::format_fixed(plan.approach_offset.hip_height_m * 1e3, 1) << "\n"
      << "  head_yaw_deg: " << util::format_fixed(util::rad_to_deg(plan.approach_offset.head_yaw_rad), 3)
      << "\n"
      << "  head_pitch_deg: " << util::format_fixed(util::rad_to_deg(plan.approach_offset.head_pitch_rad), 3)
      << "\n"
      << poses_to_yaml(plan.poses);
  return out.str();
}

std::optional<StanceOffset> read_approach_offset(const std::string& pose_file) {
  const config::Fields root = config::YamlFile::load(pose_file).root();
  if (!root.has("approach")) return std::nullopt;
  return stance_offset(root.map("approach"), StanceOffset{});
}

}  // namespace naoloop::pose_planning
