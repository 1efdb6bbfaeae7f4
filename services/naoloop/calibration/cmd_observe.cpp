// naoloop observe: observability of the calibration parameters for a pose set
// (planning/observability.h).
//
//   naoloop observe [--poses FILE] [--json OUT] [--formulation closed-loop|left-leg | --no-closed-loop]
//                   [--residual image|ground] [--no-inertial] [--enable P]... [--disable P]...
//                   [--joint-noise-deg S] [--rank-tol T] [--config YAML] [--urdf FILE] [--cameras YAML]
//                   [--board YAML]
// Prints each pose's check (plan_pose: IK, joint limits, marker visibility), the singular values of
// the sigma-scaled Jacobian at the nominal model, rank against the number of enabled parameters,
// condition number, the indices O1 to O5, log det(J^T J), the Cramer-Rao bound of each parameter and,
// for a rank-deficient set, the unobservable directions as parameter combinations.
// Exit code: 0 full rank and every pose usable, 1 rank deficient or a pose unusable, 2 bad input.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/pose_planning/observability.h"
#include "calibration/pose_planning/pose_file.h"
#include "calibration/pose_planning/task_accuracy.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/util/config_dir.h"

namespace naoloop::cli {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

struct ObserveCliOptions {
  std::string poses = util::config_path("calibration/poses.yaml");
  std::string json_out;
  std::string formulation = "closed-loop";
  bool no_closed_loop = false;
  std::string residual;
  bool no_inertial = false;
  std::vector<std::string> enable, disable;
  double joint_noise_deg = 0.0;
  double rank_tolerance = 1e-9;
  std::string config = util::config_path("calibration/default.yaml");
  std::string urdf = util::config_path("robots/nao.urdf");
  std::string cameras = util::config_path("cameras/nao_v6.yaml");
  std::string board = util::config_path("markers/default_board.yaml");
};

int param_or_throw(const std::string& name) {
  const auto p = calibration::param_from_name(name);
  if (!p) throw std::invalid_argument("unknown parameter '" + name + "'");
  return *p;
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

nlohmann::json direction_json(const pose_planning::Direction& d) {
  nlohmann::json terms = nlohmann::json::object();
  for (const auto& t : d.terms) terms[calibration::kParamNames[t.param]] = t.coefficient;
  return {{"text", d.text}, {"terms", terms}};
}

// The settings file with the flags' changes.
calibration::CalibrationSettings observe_settings(const ObserveCliOptions& o) {
  calibration::CalibrationSettings settings = calibration::load_settings(o.config);
  if (!o.residual.empty()) settings.corner_residual = calibration::corner_residual_from_name(o.residual);
  if (o.no_inertial) settings.inertial_residual = false;
  for (const auto& name : o.enable) settings.enabled[param_or_throw(name)] = true;
  for (const auto& name : o.disable) settings.enabled[param_or_throw(name)] = false;
  if (!(o.rank_tolerance > 0 && o.rank_tolerance < 1))
    throw std::invalid_argument("--rank-tol must be in (0, 1)");
  if (!(o.joint_noise_deg >= 0)) throw std::invalid_argument("--joint-noise-deg must be >= 0");
  return settings;
}

// Each pose planned, printed with its visible corners; the problems of the unusable ones.
std::vector<std::string> check_poses(const calibration::CalibrationSetup& setup,
                                     const calibration::CalibrationSettings& settings,
                                     const std::vector<pose_planning::CalibrationPose>& poses) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const pose_planning::PlannedPose planned = pose_planning::plan_pose(setup, settings.feet, poses[i]);
    std::cout << "  pose " << std::setw(2) << i << ": " << std::setw(6) << poses[i].camera << " roll "
              << std::fixed << std::setprecision(1) << std::setw(6)
              << poses[i].stance.torso_roll_rad * kDegPerRad << " pitch " << std::setw(6)
              << poses[i].stance.torso_pitch_rad * kDegPerRad << " hip " << std::setw(5)
              << poses[i].stance.hip_height_m * 1e3 << " mm, head yaw " << std::setw(6)
              << poses[i].stance.head_yaw_rad * kDegPerRad << " pitch " << std::setw(6)
              << poses[i].stance.head_pitch_rad * kDegPerRad << ": " << planned.corners_visible
              << "/9 corners" << (planned.usable() ? "" : "  UNUSABLE") << "\n";
    for (const auto& p : planned.problems) {
      std::cout << "           " << p << "\n";
      problems.push_back("pose " + std::to_string(i) + ": " + p);
    }
  }
  return problems;
}

// Formulation, rank, conditioning, singular values and each parameter's bound.
void print_observability(const pose_planning::ObservabilityReport& r,
                         const pose_planning::ObserveOptions& options,
                         const calibration::CalibrationSettings& settings) {
  const int n = static_cast<int>(r.params.size());
  std::cout << "\nformulation: " << pose_planning::name_of(options.formulation) << " ("
            << calibration::name_of(settings.corner_residual) << " corners"
            << (options.formulation == pose_planning::Formulation::kClosedLoop &&
                        settings.closed_loop_residual
                    ? ", closed loop"
                    : "")
            << (settings.inertial_residual ? ", inertial" : "") << "), " << r.residuals << " residuals\n";
  std::cout << "rank: " << r.rank << " of " << n << " enabled parameters ("
            << (r.full_rank() ? "full rank" : "RANK DEFICIENT") << ", tolerance " << std::scientific
            << std::setprecision(0) << r.rank_tolerance << " * s_1)\n"
            << std::setprecision(4);
  std::cout << "condition number: "
            << (std::isfinite(r.condition_number) ? std::to_string(r.condition_number)
                                                  : std::string("infinite"))
            << "\n";
  std::cout << "O1 " << r.o1 << "  O2 " << r.o2 << "  O3 " << r.o3 << "  O4 " << r.o4 << "  O5 " << r.o5
            << "\n";
  std::cout << "log det(J^T J): " << std::fixed << std::setprecision(3) << r.log_det << "\n\n";
  std::cout << "singular values (descending):";
  for (int i = 0; i < n; ++i) {
    std::cout << (i % 7 == 0 ? "\n  " : " ") << std::scientific << std::setprecision(3)
              << r.singular_values(i);
  }
  std::cout << "\n\n"
            << std::left << std::setw(20) << "parameter" << std::right << std::setw(12) << "bound_deg"
            << "\n";
  for (int i = 0; i < n; ++i) {
    std::cout << std::left << std::setw(20) << calibration::kParamNames[r.params[i]] << std::right
              << std::fixed << std::setw(12) << std::setprecision(4);
    if (std::isfinite(r.bound_rad[i])) {
      std::cout << r.bound_rad[i] * kDegPerRad;
    } else {
      std::cout << "-";
    }
    std::cout << "\n";
  }
  std::cout << "(Cramer-Rao bound of each parameter for noise at the configured sigmas)\n";
}

// The working stance's ground and torso bounds (full rank), or the unobservable directions.
pose_planning::TaskFigures print_task_figures(const calibration::CalibrationSetup& setup,
                                              const calibration::CalibrationSettings& settings,
                                              const pose_planning::ObservabilityReport& r) {
  pose_planning::TaskFigures task;
  const std::vector<double> distances = {1.0, 3.0};
  if (r.full_rank()) {
    task = pose_planning::task_bounds(
        pose_planning::task_sensitivity(setup, settings.feet, kinematics::CameraId::kTop,
                                        calibration::ParamVector{}, distances),
        r.covariance_rad2, r.params);
    std::cout << "working stance, top camera: ground bound " << std::setprecision(2) << task.ground_m[0] * 1e3
              << " mm at 1 m, " << task.ground_m[1] * 1e3 << " mm at 3 m; torso bound roll "
              << std::setprecision(4) << task.torso_roll_rad * kDegPerRad << " deg, pitch "
              << task.torso_pitch_rad * kDegPerRad << " deg\n";
    std::cout << "weakest direction: " << r.weakest.text << "\n";
  } else {
    std::cout << "\nunobservable directions (" << r.unobservable.size() << "):\n";
    for (const auto& d : r.unobservable) std::cout << "  " << d.text << "\n";
  }
  return task;
}

void write_observe_json(const ObserveCliOptions& o, const pose_planning::ObservabilityReport& r,
                        const pose_planning::ObserveOptions& options,
                        const calibration::CalibrationSettings& settings,
                        const pose_planning::TaskFigures& task, const std::vector<std::string>& problems) {
  const int n = static_cast<int>(r.params.size());
  nlohmann::json j;
  j["poses_file"] = o.poses;
  j["poses"] = r.poses;
  j["formulation"] = pose_planning::name_of(options.formulation);
  j["corner_residual"] = calibration::name_of(settings.corner_residual);
  j["residuals"] = r.residuals;
  nlohmann::json names = nlohmann::json::array(), bounds = nlohmann::json::object();
  for (int i = 0; i < n; ++i) {
    names.push_back(calibration::kParamNames[r.params[i]]);
    bounds[calibration::kParamNames[r.params[i]]] = finite_or_null(r.bound_rad[i] * kDegPerRad);
  }
  j["parameters"] = names;
  j["singular_values"] = std::vector<double>(r.singular_values.data(), r.singular_values.data() + n);
  j["rank"] = r.rank;
  j["enabled_parameters"] = n;
  j["full_rank"] = r.full_rank();
  j["rank_tolerance"] = r.rank_tolerance;
  j["condition_number"] = finite_or_null(r.condition_number);
  j["O1"] = r.o1;
  j["O2"] = r.o2;
  j["O3"] = r.o3;
  j["O4"] = r.o4;
  j["O5"] = r.o5;
  j["log_det_jtj"] = finite_or_null(r.log_det);
  j["bound_deg"] = bounds;
  if (r.full_rank()) {
    j["ground_bound_mm"] = {{"1m", task.ground_m[0] * 1e3}, {"3m", task.ground_m[1] * 1e3}};
    j["torso_bound_deg"] = {{"roll", task.torso_roll_rad * kDegPerRad},
                            {"pitch", task.torso_pitch_rad * kDegPerRad}};
  }
  nlohmann::json unobservable = nlohmann::json::array();
  for (const auto& d : r.unobservable) unobservable.push_back(direction_json(d));
  j["unobservable"] = unobservable;
  j["weakest"] = direction_json(r.weakest);
  j["pose_problems"] = problems;
  std::ofstream out(o.json_out);
  if (!out) throw std::runtime_error("cannot write '" + o.json_out + "'");
  out << j.dump(2) << "\n";
}

int run_observe(const ObserveCliOptions& o) {
  const calibration::CalibrationSettings settings = observe_settings(o);
  pose_planning::ObserveOptions options;
  options.formulation = o.no_closed_loop ? pose_planning::Formulation::kLeftLegOnly
                                         : pose_planning::formulation_from_name(o.formulation);
  options.rank_tolerance = o.rank_tolerance;
  options.joint_noise_rad = o.joint_noise_deg / kDegPerRad;
  const calibration::CalibrationSetup setup = calibration::CalibrationSetup::load(o.urdf, o.cameras, o.board);
  const std::vector<pose_planning::CalibrationPose> poses = pose_planning::read_pose_file(o.poses);

  std::cout << "poses: " << o.poses << " (" << poses.size() << ")\n";
  const std::vector<std::string> problems = check_poses(setup, settings, poses);

  const pose_planning::ObservabilityReport r = pose_planning::observe_poses(setup, settings, poses, options);
  print_observability(r, options, settings);
  const pose_planning::TaskFigures task = print_task_figures(setup, settings, r);

  if (!o.json_out.empty()) write_observe_json(o, r, options, settings, task, problems);
  return r.full_rank() && problems.empty() ? kOk : kFailed;
}

}  // namespace

void add_observe_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ObserveCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "observe", "Observability of the calibration parameters for a pose set: rank, conditioning, bounds");
  cmd->add_option("--poses", o->poses, "Pose file (YAML, planning/pose_file.h)")->capture_default_str();
  cmd->add_option("--json", o->json_out, "Write the analysis as JSON to this file");
  cmd->add_option(
         "--formulation", o->formulation,
         "closed-loop: right leg through the closed-loop residual; left-leg: the torso from the left "
         "leg only, no closed loop (the MRL-SPL published code)")
      ->check(CLI::IsMember({"closed-loop", "left-leg"}))
      ->capture_default_str();
  cmd->add_flag("--no-closed-loop", o->no_closed_loop, "Same as --formulation left-leg");
  cmd->add_option("--residual", o->residual,
                  "Corner residual: image (pixels) or ground (mm); default: settings")
      ->check(CLI::IsMember({"image", "ground"}));
  cmd->add_flag("--no-inertial", o->no_inertial,
                "Drop the inertial residual (ImuRoll/ImuPitch then unobservable)");
  cmd->add_option("--enable", o->enable, "Also estimate this parameter (e.g. RHipYawPitchDelta); repeatable");
  cmd->add_option("--disable", o->disable, "Do not estimate this parameter; repeatable");
  cmd->add_option("--joint-noise-deg", o->joint_noise_deg,
                  "Encoder noise (std) whitened into the information (0: sigmas only)")
      ->capture_default_str();
  cmd->add_option("--rank-tol", o->rank_tolerance, "Numerical rank: singular values above this times s_1")
      ->capture_default_str();
  cmd->add_option("--config", o->config, "Calibration settings (YAML)")->capture_default_str();
  cmd->add_option("--urdf", o->urdf, "Robot model (URDF)");
  cmd->add_option("--cameras", o->cameras, "Camera intrinsics (YAML)");
  cmd->add_option("--board", o->board, "Marker definition (YAML)");
  cmd->callback([o, &exit_code] { exit_code = run_observe(*o); });
}

}  // namespace naoloop::cli
