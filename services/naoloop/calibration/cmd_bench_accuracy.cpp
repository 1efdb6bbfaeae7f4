// naoloop bench-accuracy: Monte Carlo accuracy of the calibration against the Cramer-Rao bound
// (planning/accuracy_benchmark.h).
//
//   naoloop bench-accuracy [--trials N] [--seed S] [--noise-px SIGMA] [--init-error-deg E]
//                          [--diff auto|numeric | --compare-diff] [--poses FILE] [--json OUT]
//                          [--joint-noise-deg S] [--inertial-noise-deg S] [--template-noise-mm S]
//                          [--template-noise-deg S] [--backlash-deg B] [--dead-band-deg D]
//                          [--approach fixed|direct]
//                          [--target-success R] [--target-efficiency X] [--target-ground-ratio X]
//                          [--settings YAML] [--config YAML] [--urdf FILE] [--cameras YAML] [--board YAML]
// Progress on stderr; a table of bound and RMS error per parameter, success rate, efficiency, solve
// time, iterations and the task-oriented ground and torso errors against their bounds on stdout.
// Exit code: 0 every target met, 1 a target missed, 2 bad input.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/pose_planning/accuracy_benchmark.h"
#include "calibration/station/backlash_runs.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/util/config_dir.h"
#include "platform/util/format.h"

namespace naoloop::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct BenchCliOptions {
  int trials = 100;
  unsigned seed = 1;
  double noise_px = 0.5;
  double init_error_deg = 6.5;
  std::string diff = "auto";
  bool compare_diff = false;
  std::string poses = util::config_path("calibration/poses.yaml");
  std::string json_out;
  double joint_noise_deg = 0.025;
  double inertial_noise_deg = 0.2;
  double template_noise_mm = 1.0;
  double template_noise_deg = 0.5;
  double backlash_deg = 0.0;
  bool quick = false;  // 5 trials: seconds, for tests
  double dead_band_deg = -1.0;
  std::string approach = "fixed";
  double target_success = 0.99;
  double target_efficiency = 1.2;
  double target_ground_ratio = 1.2;
  std::string settings = util::config_path("calibration/planner.yaml");
  std::string config = util::config_path("calibration/default.yaml");
  std::string urdf = util::config_path("robots/nao.urdf");
  std::string cameras = util::config_path("cameras/nao_v6.yaml");
  std::string board = util::config_path("markers/default_board.yaml");
};

// The trials' options: the flags' noise, errors and approach, the planner's working stance.
pose_planning::BenchmarkOptions benchmark_options(const BenchCliOptions& c,
                                                  const pose_planning::PlannerSettings& planner) {
  pose_planning::BenchmarkOptions o;
  o.trials = c.quick ? 5 : c.trials;
  o.seed = c.seed;
  o.noise_px = c.noise_px;
  o.init_error_rad = c.init_error_deg * kDeg;
  o.joint_noise_rad = c.joint_noise_deg * kDeg;
  o.inertial_noise_rad = c.inertial_noise_deg * kDeg;
  o.template_position_m = c.template_noise_mm * 1e-3;
  o.template_rotation_rad = c.template_noise_deg * kDeg;
  o.backlash_rad = c.backlash_deg * kDeg;
  o.approach = pose_planning::approach_from_name(c.approach);
  o.approach_offset = pose_planning::read_approach_offset(c.poses).value_or(planner.approach_offset);
  o.working = planner.working;
  o.dead_band_rad = c.dead_band_deg >= 0 ? c.dead_band_deg * kDeg : -1.0;
  o.task_distances_m = planner.task_distances_m;
  if (c.compare_diff) {
    o.modes = {calibration::DiffMode::kAutomatic, calibration::DiffMode::kNumericCentral};
  } else {
    o.modes = {calibration::diff_mode_from_name(c.diff)};
  }
  return o;
}

// What ran, then each parameter's bound and RMS error per derivative mode.
void print_error_table(const BenchCliOptions& c, const pose_planning::BenchmarkOptions& o,
                       const pose_planning::BenchmarkResult& r) {
  std::cout << "poses: " << r.poses << " (" << c.poses << "), trials " << o.trials << ", seed " << o.seed
            << ", offsets uniform +-" << c.init_error_deg << " deg\n"
            << "noise: corners " << o.noise_px << " px, encoders " << c.joint_noise_deg << " deg, inertial "
            << c.inertial_noise_deg << " deg, template " << c.template_noise_mm << " mm / "
            << c.template_noise_deg << " deg; backlash " << c.backlash_deg << " deg ("
            << pose_planning::name_of(o.approach) << " approach)\n\n";
  std::cout << std::left << std::setw(20) << "parameter" << std::right << std::setw(10) << "crlb_deg";
  for (const auto& m : r.modes) {
    const std::string name = calibration::name_of(m.mode);
    std::cout << std::setw(12) << ("rms_" + name) << std::setw(8) << "ratio";
  }
  std::cout << "\n";
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    std::cout << std::left << std::setw(20) << calibration::kParamNames[r.params[i]] << std::right
              << util::format_column(r.bound_rad[i] / kDeg, 4, 10);
    for (const auto& m : r.modes) {
      std::cout << util::format_column(m.rms_error_rad[i] / kDeg, 4, 12)
                << util::format_column(m.rms_error_rad[i] / r.bound_rad[i], 2, 8);
    }
    std::cout << "\n";
  }
}

// One derivative mode: success, verdicts, efficiency, timing, task errors; true when it meets the targets.
bool print_mode(const BenchCliOptions& c, const pose_planning::BenchmarkOptions& o,
                const pose_planning::BenchmarkResult& r, const pose_planning::ModeStatistics& m) {
  const std::string name = calibration::name_of(m.mode);
  std::cout << "\n"
            << name << " derivatives:\n"
            << "  success rate " << std::fixed << std::setprecision(3) << m.success_rate << " ("
            << m.successes << "/" << o.trials << " reached the true minimum; " << m.local_minima
            << " ended above the cost at the truth)\n"
            << "  verdict of calibrate(): " << m.accepted << "/" << o.trials << " accepted"
            << (m.rejections.empty() ? std::string() : " (e.g. " + m.rejections.front() + ")") << "\n"
            << "  efficiency " << std::setprecision(3) << m.efficiency << " (largest RMS / bound, "
            << (m.efficiency_param >= 0 ? calibration::kParamNames[m.efficiency_param] : "-") << ")\n"
            << "  solve time median " << std::setprecision(1) << m.median_solve_ms << " ms (mean "
            << m.mean_solve_ms << " ms), iterations median " << std::setprecision(0) << m.median_iterations
            << ", starts mean " << std::setprecision(2) << m.mean_starts << "\n";
  bool ground_ok = true;
  for (std::size_t d = 0; d < o.task_distances_m.size(); ++d) {
    const double ratio = m.task_rms.ground_m[d] / r.task_bound.ground_m[d];
    std::cout << "  ground error at " << o.task_distances_m[d] << " m: " << std::setprecision(2)
              << m.task_rms.ground_m[d] * 1e3 << " mm RMS, bound " << r.task_bound.ground_m[d] * 1e3
              << " mm (ratio " << ratio << ")\n";
    ground_ok = ground_ok && ratio <= c.target_ground_ratio;
  }
  std::cout << "  torso in the working stance: roll " << std::setprecision(4)
            << m.task_rms.torso_roll_rad / kDeg << " deg RMS (bound " << r.task_bound.torso_roll_rad / kDeg
            << "), pitch " << m.task_rms.torso_pitch_rad / kDeg << " deg RMS (bound "
            << r.task_bound.torso_pitch_rad / kDeg << ")\n";
  if (m.successes < o.trials) {
    double worst = 0;
    int worst_param = -1;
    for (std::size_t i = 0; i < r.params.size(); ++i) {
      if (m.rms_error_all_rad[i] > worst) {
        worst = m.rms_error_all_rad[i];
        worst_param = r.params[i];
      }
    }
    std::cout << "  over all trials: largest RMS error " << std::setprecision(3) << worst / kDeg << " deg ("
              << (worst_param >= 0 ? calibration::kParamNames[worst_param] : "-") << "), ground error "
              << std::setprecision(2);
    for (std::size_t d = 0; d < o.task_distances_m.size(); ++d) {
      std::cout << (d ? ", " : "") << m.task_rms_all.ground_m[d] * 1e3 << " mm at " << o.task_distances_m[d]
                << " m";
    }
    std::cout << "\n";
  }
  const bool success_ok = m.success_rate >= c.target_success;
  const bool efficiency_ok = m.efficiency <= c.target_efficiency;
  std::cout << std::defaultfloat << "  targets: success >= " << c.target_success
            << (success_ok ? " met" : " MISSED") << ", efficiency <= " << c.target_efficiency
            << (efficiency_ok ? " met" : " MISSED") << ", ground error <= " << c.target_ground_ratio
            << " x bound" << (ground_ok ? " met" : " MISSED") << "\n";
  return success_ok && efficiency_ok && ground_ok;
}

// --compare-diff: automatic against numeric derivatives on the same trials; true when auto is faster
// and as accurate.
bool print_auto_against_numeric(const pose_planning::BenchmarkResult& r) {
  const auto& a = r.modes[0];
  const auto& n = r.modes[1];
  double worst = 0;
  for (std::size_t i = 0; i < r.params.size(); ++i)
    worst = std::max(worst, a.rms_error_rad[i] / n.rms_error_rad[i]);
  const double speed = n.median_solve_ms / a.median_solve_ms;
  std::cout << "\nauto against numeric on the same trials: numeric / auto median solve time "
            << std::setprecision(2) << speed << " (auto " << (speed >= 1 ? "faster" : "SLOWER")
            << "), worst auto / numeric RMS ratio " << std::setprecision(4) << worst << " (auto "
            << (worst <= 1.0 + 1e-3 ? "as accurate" : "LESS accurate") << ")\n";
  return speed >= 1.0 && worst <= 1.0 + 1e-3;
}

int run_bench(const BenchCliOptions& c) {
  const calibration::CalibrationSettings settings = calibration::load_settings(c.config);
  const pose_planning::PlannerSettings planner = pose_planning::load_planner_settings(c.settings);
  const calibration::CalibrationSetup setup = calibration::CalibrationSetup::load(c.urdf, c.cameras, c.board);
  const std::vector<pose_planning::CalibrationPose> poses = pose_planning::read_pose_file(c.poses);

  const pose_planning::BenchmarkOptions o = benchmark_options(c, planner);

  std::cerr << "bench-accuracy: " << poses.size() << " poses from " << c.poses << ", " << o.trials
            << " trials, seed " << o.seed << "\n";
  const int every = std::max(1, o.trials / 20);
  const pose_planning::BenchmarkResult r = pose_planning::run_accuracy_benchmark(
      setup, settings, poses, o, [every](int done, int total, const std::string& status) {
        if (done % every == 0 || done == total) {
          std::cerr << "bench-accuracy: trial " << done << "/" << total << ": " << status << "\n";
        }
      });

  print_error_table(c, o, r);
  bool ok = true;
  for (const auto& m : r.modes) ok = print_mode(c, o, r, m) && ok;
  if (r.modes.size() == 2) ok = print_auto_against_numeric(r) && ok;
  nlohmann::ordered_json measured;
  if (c.backlash_deg > 0) {
    bool measured_ok = true;
    measured =
        station::run_backlash_bench(setup, settings, poses, o.backlash_rad, o.trials, o.seed, o.noise_px,
                                    o.joint_noise_rad, c.target_efficiency, std::cout, measured_ok);
    ok = ok && measured_ok;
  }
  std::cout << std::defaultfloat << "\nmachine: " << r.machine_cpus << " cpus, one solver thread; total "
            << std::fixed << std::setprecision(1) << r.total_time_s << " s\n";
  if (!c.json_out.empty()) {
    std::ofstream out(c.json_out);
    if (!out) throw std::runtime_error("cannot write '" + c.json_out + "'");
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(pose_planning::benchmark_json(r, c.poses));
    if (!measured.is_null()) doc["measured_backlash"] = measured;
    out << doc.dump(2) << "\n";
    std::cout << "result: " << c.json_out << "\n";
  }
  return ok ? kOk : kFailed;
}

}  // namespace

void add_bench_accuracy_command(CLI::App& app, int& exit_code) {
  auto c = std::make_shared<BenchCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-accuracy", "Monte Carlo accuracy of the calibration against the Cramer-Rao bound (no images)");
  cmd->add_option("--trials", c->trials, "Number of trials")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed", c->seed, "Random seed (the results are deterministic per seed)")
      ->capture_default_str();
  cmd->add_option("--noise-px", c->noise_px, "Corner noise (std, px per coordinate)")->capture_default_str();
  cmd->add_option("--init-error-deg", c->init_error_deg, "Hidden offsets uniform in +- this (deg)")
      ->capture_default_str();
  cmd->add_option("--diff", c->diff, "Derivatives: auto (exact) or numeric (central differences)")
      ->check(CLI::IsMember({"auto", "numeric"}))
      ->capture_default_str();
  cmd->add_flag(
      "--compare-diff", c->compare_diff,
      "Solve every trial with both auto and numeric derivatives; print the speed and accuracy ratio");
  cmd->add_option("--poses", c->poses, "Pose file (YAML)")->capture_default_str();
  cmd->add_option("--json", c->json_out, "Write the result as JSON to this file");
  cmd->add_option("--joint-noise-deg", c->joint_noise_deg, "Encoder noise (std, deg)")->capture_default_str();
  cmd->add_option("--inertial-noise-deg", c->inertial_noise_deg, "Inertial roll/pitch noise (std, deg)")
      ->capture_default_str();
  cmd->add_option("--template-noise-mm", c->template_noise_mm,
                  "Right sole position in the template (std, mm)")
      ->capture_default_str();
  cmd->add_option("--template-noise-deg", c->template_noise_deg,
                  "Right sole rotation in the template (std, deg)")
      ->capture_default_str();
  cmd->add_option("--backlash-deg", c->backlash_deg,
                  "Simulated backlash: true = measured + offset +- B by the direction of the last move; "
                  "B > 0 also runs the measured-backlash Monte Carlo (poses from both sides, offsets and "
                  "each joint's play against their Cramer-Rao bounds)")
      ->capture_default_str();
  cmd->add_flag("--quick", c->quick, "5 trials (seconds; the form tests run)");
  cmd->add_option("--dead-band-deg", c->dead_band_deg,
                  "A joint moving less keeps its backlash side (default: 2 x backlash)");
  cmd->add_option(
         "--approach", c->approach,
         "fixed: every pose from its approach pose (the pose file's offset); direct: from the previous pose")
      ->check(CLI::IsMember({"fixed", "direct"}))
      ->capture_default_str();
  cmd->add_option("--target-success", c->target_success, "Target: success rate at least")
      ->capture_default_str();
  cmd->add_option("--target-efficiency", c->target_efficiency, "Target: efficiency at most")
      ->capture_default_str();
  cmd->add_option("--target-ground-ratio", c->target_ground_ratio, "Target: ground error / bound at most")
      ->capture_default_str();
  cmd->add_option("--settings", c->settings, "Planner settings (working stance, approach offset)")
      ->capture_default_str();
  cmd->add_option("--config", c->config, "Calibration settings (YAML)")->capture_default_str();
  cmd->add_option("--urdf", c->urdf, "Robot model (URDF)");
  cmd->add_option("--cameras", c->cameras, "Camera intrinsics (YAML)");
  cmd->add_option("--board", c->board, "Marker definition (YAML)");
  cmd->callback([c, &exit_code] { exit_code = run_bench(*c); });
}

}  // namespace naoloop::cli
