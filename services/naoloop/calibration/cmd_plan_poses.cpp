// naoloop plan-poses: the smallest fully observable, best conditioned calibration pose set
// (planning/pose_planner.h; settings config/calibration/planner.yaml).
//
//   naoloop plan-poses [--out FILE] [--max-poses N | --count N] [--criterion
//   d-optimal|a-optimal|solve-std|task] [--json OUT]
//                      [--torso-roll-deg A,B,..] [--torso-pitch-deg A,B,..] [--hip-height-mm A,B,..]
//                      [--candidate-cameras top,bottom] [--enable P]... [--disable P]... [--settings YAML]
//                      [--config YAML] [--urdf FILE]
//                      [--cameras YAML] [--board YAML]
// Prints, for each number of poses N up to --max-poses, the rank, condition number, log det, the
// largest Cramer-Rao bound and the task-oriented bounds (top camera ground error at 1 m and 3 m and
// torso roll/pitch in the working stance) the planner reaches; then the chosen set. --out writes it
// as a pose file (with the approach offset the station uses against backlash).
// Exit code: 0 the chosen set meets the targets of the settings, 1 it does not, 2 bad input.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/pose_planning/pose_planner.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/util/config_dir.h"
#include "platform/util/format.h"

namespace naoloop::cli {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

struct PlanCliOptions {
  std::string out;
  std::string json_out;
  int max_poses = 0;  // 0: from the settings
  int count = 0;      // 0: the smallest N meeting the targets
  std::string criterion;
  std::vector<double> roll_deg, pitch_deg, hip_mm;
  std::vector<std::string> cameras;
  std::vector<std::string> enable, disable;
  std::string settings = util::config_path("calibration/planner.yaml");
  std::string config = util::config_path("calibration/default.yaml");
  std::string urdf = util::config_path("robots/nao.urdf");
  std::string camera_intrinsics = util::config_path("cameras/nao_v6.yaml");
  std::string board = util::config_path("markers/default_board.yaml");
};

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

// The calibration settings with --enable and --disable.
calibration::CalibrationSettings plan_settings(const PlanCliOptions& o) {
  calibration::CalibrationSettings settings = calibration::load_settings(o.config);
  for (const auto& names : {std::make_pair(&o.enable, true), std::make_pair(&o.disable, false)}) {
    for (const auto& name : *names.first) {
      const auto p = calibration::param_from_name(name);
      if (!p) throw std::invalid_argument("unknown parameter '" + name + "'");
      settings.enabled[*p] = names.second;
    }
  }
  return settings;
}

// The planner settings with the flags' candidates, counts and criterion.
pose_planning::PlannerSettings planner_settings(const PlanCliOptions& o) {
  pose_planning::PlannerSettings planner = pose_planning::load_planner_settings(o.settings);
  if (o.max_poses < 0) throw std::invalid_argument("--max-poses must be >= 1");
  if (o.max_poses > 0) planner.max_poses = o.max_poses;
  if (o.count < 0) throw std::invalid_argument("--count must be >= 1");
  planner.exact_poses = o.count;
  constexpr double kDeg = M_PI / 180.0;
  if (!o.roll_deg.empty()) planner.torso_roll_rad.clear();
  for (double v : o.roll_deg) planner.torso_roll_rad.push_back(v * kDeg);
  if (!o.pitch_deg.empty()) planner.torso_pitch_rad.clear();
  for (double v : o.pitch_deg) planner.torso_pitch_rad.push_back(v * kDeg);
  if (!o.hip_mm.empty()) planner.hip_height_m.clear();
  for (double v : o.hip_mm) planner.hip_height_m.push_back(v * 1e-3);
  if (!o.cameras.empty()) planner.cameras = o.cameras;
  if (!o.criterion.empty()) planner.criterion = pose_planning::criterion_from_name(o.criterion);
  return planner;
}

// The candidates, then one row per number of poses: rank, conditioning, bounds, the predicted std.
void print_plan_steps(const pose_planning::PosePlan& plan, const pose_planning::PlannerSettings& planner,
                      const calibration::CalibrationSettings& settings) {
  std::cout << "candidates: " << plan.candidates_total << " in the grid, " << plan.candidates_reachable
            << " reachable with the marker in view, " << plan.candidates_fixed_side
            << " with every joint approached from its working-configuration side\n";
  std::cout << "criterion: " << pose_planning::name_of(planner.criterion) << ", encoder noise "
            << planner.joint_noise_rad * kDegPerRad << " deg in the information, " << plan.params.size()
            << " parameters\n\n";
  std::cout << std::setw(3) << "N" << std::setw(7) << "rank" << std::setw(12) << "condition" << std::setw(10)
            << "log_det" << std::setw(11) << "max_bound"
            << "  " << std::left << std::setw(14) << "(parameter)" << std::right;
  for (double d : planner.task_distances_m)
    std::cout << std::setw(9) << ("g" + util::format_column(d, 0, 0) + "m_mm");
  std::cout << std::setw(11) << "torso_roll" << std::setw(12) << "torso_pitch" << std::setw(12) << "solve_std"
            << "\n";
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const pose_planning::PlanStep& s = plan.steps[k];
    const pose_planning::ObservabilityReport& r = s.observability;
    double worst = -1;
    int worst_param = -1;
    for (std::size_t i = 0; i < r.params.size(); ++i) {
      if (std::isfinite(r.bound_rad[i]) && r.bound_rad[i] > worst) {
        worst = r.bound_rad[i];
        worst_param = r.params[i];
      }
    }
    std::cout << std::setw(3) << s.poses << std::setw(4) << r.rank << "/" << std::setw(2) << r.params.size()
              << util::format_column(r.condition_number, 1, 12) << util::format_column(r.log_det, 2, 10)
              << util::format_column(r.full_rank() ? worst * kDegPerRad : NAN, 3, 11) << "  " << std::left
              << std::setw(14)
              << (r.full_rank() && worst_param >= 0 ? calibration::kParamNames[worst_param] : "")
              << std::right;
    for (double g : s.task_bound.ground_m) std::cout << util::format_column(g * 1e3, 1, 9);
    std::cout << util::format_column(s.task_bound.torso_roll_rad * kDegPerRad, 3, 11)
              << util::format_column(s.task_bound.torso_pitch_rad * kDegPerRad, 3, 12)
              << util::format_column(
                     *std::max_element(s.verdict_std_rad.begin(), s.verdict_std_rad.end()) * kDegPerRad, 3,
                     12)
              << (static_cast<int>(k) == plan.chosen_step ? "  <- chosen" : "") << "\n";
  }
  std::cout
      << "(bounds: Cramer-Rao, deg and mm, noise at the configured sigmas; ground: top camera in the working"
         " stance;\n solve_std: the largest std calibrate() will report, against its verdict's "
      << settings.max_std_rad * kDegPerRad << " deg)\n\n";
}

// The chosen set, pose by pose, and whether every joint stays on its working-configuration side.
void print_chosen_poses(const pose_planning::PosePlan& plan, const pose_planning::PlannerSettings& planner) {
  const pose_planning::PlanStep& chosen = plan.steps[static_cast<std::size_t>(plan.chosen_step)];
  std::cout << "chosen: " << chosen.poses << " poses ("
            << (plan.targets_met ? "targets met" : "TARGETS NOT MET: the largest set is given") << ")\n";
  for (std::size_t i = 0; i < plan.poses.size(); ++i) {
    const auto& p = plan.poses[i];
    std::cout << "  " << std::setw(2) << i << ": " << std::setw(6) << p.camera << " roll "
              << util::format_column(p.stance.torso_roll_rad * kDegPerRad, 1, 6) << " pitch "
              << util::format_column(p.stance.torso_pitch_rad * kDegPerRad, 1, 6) << " hip "
              << util::format_column(p.stance.hip_height_m * 1e3, 0, 4) << " mm, head yaw "
              << util::format_column(p.stance.head_yaw_rad * kDegPerRad, 1, 6) << " pitch "
              << util::format_column(p.stance.head_pitch_rad * kDegPerRad, 1, 6) << "\n";
  }
  std::cout
      << "backlash: every joint on its working-configuration side in every pose (approach offset, dead band "
      << planner.min_approach_move_rad * kDegPerRad << " deg): " << (plan.fixed_side_verified ? "yes" : "NO")
      << "\n";
  for (const auto& p : plan.side_problems) std::cout << "  " << p << "\n";
}

void write_plan_json(const std::string& path, const pose_planning::PosePlan& plan,
                     const pose_planning::PlannerSettings& planner) {
  nlohmann::json j;
  j["candidates"] = {{"grid", plan.candidates_total},
                     {"reachable", plan.candidates_reachable},
                     {"fixed_side", plan.candidates_fixed_side}};
  j["criterion"] = pose_planning::name_of(planner.criterion);
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : plan.steps) {
    nlohmann::json step;
    step["poses"] = s.poses;
    step["rank"] = s.observability.rank;
    step["full_rank"] = s.observability.full_rank();
    step["condition_number"] = finite_or_null(s.observability.condition_number);
    step["log_det_jtj"] = finite_or_null(s.observability.log_det);
    nlohmann::json bounds = nlohmann::json::object();
    for (std::size_t i = 0; i < s.observability.params.size(); ++i) {
      bounds[calibration::kParamNames[s.observability.params[i]]] =
          finite_or_null(s.observability.bound_rad[i] * kDegPerRad);
    }
    step["crlb_deg"] = bounds;
    nlohmann::json ground = nlohmann::json::object();
    for (std::size_t d = 0; d < planner.task_distances_m.size(); ++d) {
      std::ostringstream key;
      key << planner.task_distances_m[d] << "m";
      ground[key.str()] = finite_or_null(s.task_bound.ground_m[d] * 1e3);
    }
    step["ground_bound_mm"] = ground;
    step["torso_bound_deg"] = {{"roll", finite_or_null(s.task_bound.torso_roll_rad * kDegPerRad)},
                               {"pitch", finite_or_null(s.task_bound.torso_pitch_rad * kDegPerRad)}};
    nlohmann::json verdict = nlohmann::json::object();
    for (std::size_t i = 0; i < s.observability.params.size(); ++i) {
      verdict[calibration::kParamNames[s.observability.params[i]]] =
          finite_or_null(s.verdict_std_rad[i] * kDegPerRad);
    }
    step["predicted_solve_std_deg"] = verdict;
    step["expected_reduced_chi2"] = finite_or_null(s.expected_reduced_chi2);
    step["meets_targets"] = s.meets_targets;
    steps.push_back(step);
  }
  j["steps"] = steps;
  j["chosen_poses"] = plan.steps[static_cast<std::size_t>(plan.chosen_step)].poses;
  j["targets_met"] = plan.targets_met;
  j["fixed_side_verified"] = plan.fixed_side_verified;
  j["side_problems"] = plan.side_problems;
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << j.dump(2) << "\n";
}

int run_plan(const PlanCliOptions& o) {
  const calibration::CalibrationSettings settings = plan_settings(o);
  const pose_planning::PlannerSettings planner = planner_settings(o);
  const calibration::CalibrationSetup setup =
      calibration::CalibrationSetup::load(o.urdf, o.camera_intrinsics, o.board);

  const pose_planning::PosePlan plan = pose_planning::plan_poses(
      setup, settings, planner, [](const std::string& text) { std::cerr << "plan-poses: " << text << "\n"; });

  print_plan_steps(plan, planner, settings);
  print_chosen_poses(plan, planner);
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    if (!out) throw std::runtime_error("cannot write '" + o.out + "'");
    out << pose_planning::plan_to_yaml(plan, planner);
    std::cout << "pose file: " << o.out << "\n";
  }
  if (!o.json_out.empty()) write_plan_json(o.json_out, plan, planner);
  return plan.targets_met ? kOk : kFailed;
}

}  // namespace

void add_plan_poses_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlanCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan-poses", "Plan the smallest fully observable, best conditioned calibration pose set");
  cmd->add_option("--out", o->out, "Write the planned pose file here (e.g. config/calibration/poses.yaml)");
  cmd->add_option("--max-poses", o->max_poses, "Plan up to this many poses and print the bounds for each N");
  cmd->add_option("--count", o->count, "Plan exactly this many poses (the targets are only reported)");
  cmd->add_option("--torso-roll-deg", o->roll_deg, "Candidate torso rolls (replaces the settings' list)")
      ->delimiter(',');
  cmd->add_option("--torso-pitch-deg", o->pitch_deg, "Candidate torso pitches (replaces the settings' list)")
      ->delimiter(',');
  cmd->add_option("--hip-height-mm", o->hip_mm, "Candidate hip heights (replaces the settings' list)")
      ->delimiter(',');
  cmd->add_option("--candidate-cameras", o->cameras,
                  "Candidate cameras: top, bottom (replaces the settings' list)")
      ->delimiter(',')
      ->check(CLI::IsMember({"top", "bottom"}));
  cmd->add_option("--enable", o->enable, "Also estimate this parameter (e.g. RHipYawPitchDelta); repeatable");
  cmd->add_option("--disable", o->disable, "Do not estimate this parameter; repeatable");
  cmd->add_option("--criterion", o->criterion,
                  "d-optimal (log det), a-optimal (sum of variances), solve-std (largest std calibrate() "
                  "reports) or task "
                  "(working-stance errors)")
      ->check(CLI::IsMember({"d-optimal", "a-optimal", "solve-std", "task"}));
  cmd->add_option("--json", o->json_out, "Write the figures for each N as JSON to this file");
  cmd->add_option("--settings", o->settings, "Planner settings (YAML)")->capture_default_str();
  cmd->add_option("--config", o->config, "Calibration settings (YAML)")->capture_default_str();
  cmd->add_option("--urdf", o->urdf, "Robot model (URDF)");
  cmd->add_option("--cameras", o->camera_intrinsics, "Camera intrinsics (YAML)");
  cmd->add_option("--board", o->board, "Marker definition (YAML)");
  cmd->callback([o, &exit_code] { exit_code = run_plan(*o); });
}

}  // namespace naoloop::cli
