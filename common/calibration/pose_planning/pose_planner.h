// Pose planning: the smallest set of calibration poses that makes every enabled parameter
// observable, best conditioned, near the working configuration, each joint approached from a fixed
// side (settings: config/calibration/planner.yaml).
//
// Candidates: every combination of torso roll, torso pitch and hip height of the grid, for each
// camera, with the head angles that put the marker's centre in the image centre (through the
// nominal model) plus the grid's head offsets. A candidate is kept when plan_pose() accepts it
// (IK with both feet in the template, joint limits, all marker corners in the image with a margin),
// when its approach pose (below) is within the joint limits, and, with require_fixed_approach, when
// every joint reaches it from the same side as in the working configuration.
//
// Approach (backlash): the station reaches each pose from its approach pose, the pose moved by the
// fixed stance offset `approach_offset` (e.g. 2 deg more roll and pitch, 10 mm higher), so every
// joint takes up its backlash on one side. The sign of each joint's last move is
// sign(theta(pose) - theta(approach pose)), or none for a move inside the dead band
// (min_approach_move); a candidate qualifies when these signs equal those of the working
// configuration approached the same way, and a joint the approach does not move there (ankle rolls
// and HipYawPitch barely move with the stance offset) stays within half the dead band of its
// working angle, so that no travel between poses moves it across the dead band. The planned order is then
// checked move by move (backlash_sides()): with every joint on the same side in every pose and in the working
// configuration, the backlash is one constant per joint, which the offsets absorb.
//
// Selection on the Fisher information of each candidate (its rows of the sigma-scaled Jacobian at
// the nominal model, whitened for encoder noise; observability.h):
//   d-optimal  maximise log det(A_S + P0),  A_S = sum of the chosen candidates' J^T J
//   a-optimal  minimise log trace((A_S + P0)^-1): the sum of the parameters' variances
//   solve-std  minimise the largest std calibrate() will report (below: its verdict's quantity)
//   task       minimise log trace(W (A_S + P0)^-1), W = sum_d G_d^T G_d / d^2 + T^T T with the
//              working stance's ground sensitivities G_d and torso sensitivity T (task_accuracy.h):
//              the squared angular errors a user of the calibration sees
// minus proximity_weight * (sum of the chosen candidates' squared scaled distances to the working
// configuration). P0 = I / prior_std^2 is a weak prior (the offsets' spread) that only ranks
// rank-deficient sets. For N = 1 .. max_poses: the set of N-1 plus the best addition, then
// exchanges (swap a chosen pose for a candidate while the criterion improves: Fedorov's exchange).
// The plan is the smallest N whose set is full rank, has a condition number at most
// max_condition_number, ground bounds at most max_ground_bound (one per task distance), torso
// bounds at most max_torso_bound, and (with verdict_std_margin > 0) whose predicted calibrate() std
// stays below that fraction of the verdict's max_std for every parameter; without such an N the plan is the
// largest N (and reports that its targets are not met). With exact_poses the plan has that many poses.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration/pose_planning/observability.h"
#include "calibration/pose_planning/pose_file.h"
#include "calibration/pose_planning/task_accuracy.h"
#include "platform/util/angles.h"

namespace naoloop::pose_planning {

// A move in stance coordinates.
struct StanceOffset {
  double torso_roll_rad = 0.0;
  double torso_pitch_rad = 0.0;
  double hip_height_m = 0.0;
  double head_yaw_rad = 0.0;
  double head_pitch_rad = 0.0;
};

enum class Criterion { kDOptimal, kAOptimal, kSolveStd, kTask };
// "d-optimal" | "a-optimal" | "solve-std" | "task"; throws
Criterion criterion_from_name(const std::string& name);
const char* name_of(Criterion criterion);

struct PlannerSettings {
  // Candidates.
  std::vector<double> torso_roll_rad;
  std::vector<double> torso_pitch_rad;
  std::vector<double> hip_height_m;
  std::vector<std::string> cameras = {"bottom", "top"};
  std::vector<double> head_yaw_offset_rad = {0.0};  // around the head angles centring the marker
  std::vector<double> head_pitch_offset_rad = {0.0};
  double margin_px = 8.0;  // marker corners at least this far inside the image

  // Working configuration and what "near" means: squared distance sum((x - working) / scale)^2.
  kinematics::StancePose working;  // upright, hip 0.22 m, head straight
  StanceOffset distance_scale;
  double proximity_weight = 0.0;  // criterion units per unit of squared scaled distance

  // Approach.
  StanceOffset approach_offset;  // approach pose = pose + offset
  bool require_fixed_approach = true;
  double min_approach_move_rad = util::deg_to_rad(0.5);  // the dead band: a smaller move keeps the side

  // Selection.
  Criterion criterion = Criterion::kDOptimal;
  int max_poses = 8;
  double prior_std_rad = util::deg_to_rad(6.5 / std::sqrt(3.0));
  double joint_noise_rad = 0.0;  // encoder noise in the information (whitening, observability.h)
  double rank_tolerance = 1e-9;
  int max_exchange_passes = 30;
  std::vector<double> task_distances_m = {1.0, 3.0};  // top camera, working stance
  double max_condition_number = 1e4;
  std::vector<double> max_ground_bound_m;  // per task distance; empty: no bound target
  // calibrate()'s verdict rejects a std above the calibration settings' max_std: with a margin > 0
  // every predicted std must stay below this fraction of it (the realised reduced chi^2 scatters
  // around its expectation); 0: only reported.
  double verdict_std_margin = 0.0;
  double max_torso_bound_rad = 0.0;  // roll and pitch; 0: no bound target
  int exact_poses = 0;               // > 0: plan exactly this many poses (targets only reported)

  static PlannerSettings defaults();  // the same as config/calibration/planner.yaml
};

// Throws std::invalid_argument naming the file and the bad field.
PlannerSettings load_planner_settings(const std::string& path);
std::string default_planner_settings_file();  // config/calibration/planner.yaml

// The measured joints whose backlash side matters, as the parameters of their offsets
// (HipYawPitch, L/R leg joints, HeadYaw, HeadPitch).
inline constexpr int kApproachJoints = 13;
const std::array<int, kApproachJoints>& approach_joint_params();
using ApproachSigns = std::array<int, kApproachJoints>;  // +1 from below, -1 from above, 0 no move

CalibrationPose approach_pose(const CalibrationPose& pose, const StanceOffset& offset);
// True (nominal) joint angles of a pose in approach_joint_params() order; throws if out of reach.
std::array<double, kApproachJoints> pose_joint_angles(const calibration::CalibrationSetup& setup,
                                                      const kinematics::FeetPlacement& feet,
                                                      const CalibrationPose& pose);
// sign(theta(to) - theta(from)) per joint, 0 for moves below min_move_rad.
ApproachSigns move_signs(const std::array<double, kApproachJoints>& from,
                         const std::array<double, kApproachJoints>& to, double min_move_rad);

// Backlash sides: a joint's side is the direction of its last move larger than the dead band
// (a smaller move does not cross the gear's play). The robot starts in the working stance reached
// from its approach pose (joints that do not move then start at +1). kFixed: the station reaches
// each pose from its approach pose; kDirect: straight from the previous pose.
enum class Approach { kFixed, kDirect };
Approach approach_from_name(const std::string& name);  // "fixed" | "direct"; throws
const char* name_of(Approach approach);

struct BacklashSides {
  std::vector<ApproachSigns> poses;  // per pose, in order
  ApproachSigns working{};
};
BacklashSides backlash_sides(const calibration::CalibrationSetup& setup,
                             const kinematics::FeetPlacement& feet, const std::vector<CalibrationPose>& poses,
                             Approach approach, const StanceOffset& approach_offset,
                             const kinematics::StancePose& working, double dead_band_rad);

// Head yaw and pitch that put the marker's centre at the image centre for a stance (nominal model),
// within the head's limits.
std::array<double, 2> centre_marker_head_angles(const calibration::CalibrationSetup& setup,
                                                const kinematics::FeetPlacement& feet,
                                                const kinematics::StancePose& stance,
                                                const std::string& camera);

struct Candidate {
  CalibrationPose pose;
  double distance2 = 0.0;    // squared scaled distance to the working configuration
  Eigen::MatrixXd jacobian;  // whitened rows of its sample, enabled-parameter columns
  Eigen::MatrixXd information;
  // For the prediction of calibrate()'s reported uncertainty (it weighs residuals as independent):
  // the sigma-scaled rows J (not whitened), J^T J, J^T S J and trace(S), S = I + sigma_q^2 J_q J_q^T
  // the residuals' covariance with encoder noise.
  Eigen::MatrixXd raw_information;
  Eigen::MatrixXd raw_noise_information;
  double noise_trace = 0.0;
  int rows = 0;
};

struct PlanStep {
  int poses = 0;
  std::vector<int> chosen;  // candidate indices
  double criterion = 0.0;   // the selection criterion (with prior and proximity)
  ObservabilityReport observability;
  TaskFigures task_bound;  // RMS bounds (infinite when rank deficient)
  // What calibrate() will report (to first order): its std (sigma-only covariance scaled by
  // max(1, sqrt(reduced chi^2))) and the expected reduced chi^2 with encoder noise.
  std::vector<double> verdict_std_rad;
  double expected_reduced_chi2 = 0.0;
  bool meets_targets = false;
};

struct PosePlan {
  std::vector<int> params;  // enabled parameters
  std::vector<Candidate> candidates;
  int candidates_total = 0;       // grid size
  int candidates_reachable = 0;   // passed plan_pose() and the approach pose's limits
  int candidates_fixed_side = 0;  // ... and the fixed-approach rule (= candidates.size())
  std::vector<PlanStep> steps;    // N = 1 .. max_poses
  int chosen_step = -1;           // index into steps
  bool targets_met = false;
  std::vector<CalibrationPose> poses;  // the plan, in station order (nearest neighbour from working)
  StanceOffset approach_offset;
  ApproachSigns working_signs{};  // the approach move of each joint in the working configuration
  // backlash_sides() of the plan in station order (kFixed, dead band min_approach_move): every joint
  // on its working-configuration side in every pose, or the joints that are not.
  bool fixed_side_verified = false;
  std::vector<std::string> side_problems;
};

using Progress = std::function<void(const std::string&)>;

PosePlan plan_poses(const calibration::CalibrationSetup& setup,
                    const calibration::CalibrationSettings& settings, const PlannerSettings& planner,
                    const Progress& progress = {});

// The planned pose file: a comment header with the plan's figures, an `approach` block and the
// `poses` list (read_pose_file() reads the poses and ignores the rest).
std::string plan_to_yaml(const PosePlan& plan, const PlannerSettings& planner);

// The `approach` block of a pose file, if it has one (angles in deg, height in mm in the file).
std::optional<StanceOffset> read_approach_offset(const std::string& pose_file);

}  // namespace naoloop::pose_planning
