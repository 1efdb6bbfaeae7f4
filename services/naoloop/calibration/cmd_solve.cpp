// naoloop solve: joint and camera calibration from a samples file (format: calibration/samples.h),
// a session the station stored (session_store.h) or the calibration samples of a recording
// (recorded_samples.h).
//
//   naoloop solve (--samples FILE | --session-dir DIR | --from FILE.mcap [--robot ID] [--session ID])
//                 [--diff auto|numeric] [--residual image|ground] [--json OUT]
//                 [--export-dir DIR] [--config YAML] [--urdf FILE] [--cameras YAML] [--board YAML]
//                 [--max-starts N]
// The defaults of the settings and the model are the files the solver service loads, so a
// recorded session solved again without options gives the service's result.
// Prints a table (parameter, estimate and standard deviation in degrees) and the verdict.
// Exit code: 0 accepted, 1 rejected (the reasons are printed), 2 bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "calibration/core/backlash_solve.h"
#include "calibration/core/calibrator.h"
#include "calibration/core/exports.h"
#include "calibration/station/session_store.h"
#include "calibration/wire/recorded_samples.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/recording/mcap_reader.h"
#include "platform/util/config_dir.h"

namespace naoloop::cli {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

struct SolveOptions {
  std::string samples;
  std::string session_dir;  // a stored session
  std::string from;         // a recording
  std::string robot;        // with --from
  std::string session;      // with --from; empty: the robot's latest
  std::string diff;         // empty: from the settings
  std::string residual;     // empty: from the settings
  std::string json_out;
  std::string export_dir;
  std::string config = util::config_path("calibration/default.yaml");
  std::string urdf = util::config_path("robots/nao.urdf");
  std::string cameras = util::config_path("cameras/nao_v6.yaml");
  std::string board = util::config_path("markers/default_board.yaml");
  int max_starts = 0;  // 0: from the settings
};

std::string cell(double value, int width, int precision, bool scientific = false) {
  if (!std::isfinite(value)) return std::string(static_cast<std::size_t>(width - 1), ' ') + "-";
  std::ostringstream out;
  if (scientific) {
    out << std::scientific;
  } else {
    out << std::fixed;
  }
  out << std::setprecision(precision) << std::setw(width) << value;
  return out.str();
}

void print_table(const calibration::CalibrationResult& r) {
  const bool truth = r.truth_rad.has_value();
  std::cout << "robot " << r.robot_id << ": " << r.samples.size() << " samples, " << r.corners.size()
            << " corners, " << r.free_parameters << " parameters, " << calibration::name_of(r.corner_residual)
            << " residual, " << calibration::name_of(r.diff) << " derivatives\n\n";
  std::cout << std::left << std::setw(20) << "parameter" << std::right << std::setw(14) << "estimate_deg"
            << std::setw(10) << "std_deg";
  if (truth) std::cout << std::setw(12) << "truth_deg" << std::setw(12) << "error_deg";
  std::cout << "\n";
  for (int i = 0; i < calibration::kNumParams; ++i) {
    std::cout << std::left << std::setw(20) << calibration::kParamNames[i] << std::right;
    if (!r.enabled[i]) {
      std::cout << std::setw(14) << "fixed 0" << std::setw(10) << "-";
    } else {
      std::cout << cell(r.estimate_rad[i] * kDegPerRad, 14, 4) << cell(r.std_rad[i] * kDegPerRad, 10, 4);
    }
    if (truth) {
      std::cout << cell((*r.truth_rad)[i] * kDegPerRad, 12, 4)
                << cell((r.estimate_rad[i] - (*r.truth_rad)[i]) * kDegPerRad, 12, 1, true);
    }
    std::cout << "\n";
  }
  std::cout << "\nHipYawPitch: " << r.hip_yaw_pitch_model << "\n";
  for (const std::string& note : r.notes) std::cout << "note: " << note << "\n";
  std::cout << "convergence: " << (r.converged ? "converged" : "NOT converged") << " (" << r.termination
            << "), start " << r.chosen_start + 1 << " of " << r.starts_tried << " tried";
  int iterations = 0;
  for (const auto& s : r.stages) {
    if (s.start == r.chosen_start) iterations += s.iterations;
  }
  std::cout << ", " << iterations << " iterations, " << std::fixed << std::setprecision(3) << r.solve_time_s
            << " s\n";
  std::cout << "residuals: corner RMS " << std::setprecision(3) << r.rms_px << " px (max " << r.max_px
            << " px)";
  if (std::isfinite(r.ground_rms_m)) std::cout << ", ground RMS " << r.ground_rms_m * 1e3 << " mm";
  std::cout << ", right-foot loop max " << r.max_loop_position_m * 1e3 << " mm / "
            << r.max_loop_rotation_rad * kDegPerRad << " deg\n";
  std::cout << "conditioning: condition number " << std::setprecision(1) << r.condition_number
            << ", reduced chi^2 " << std::setprecision(3) << r.reduced_chi2 << " (std scaled by "
            << r.std_scale << ")\n";
  std::cout << "verdict: " << (r.verdict.accepted ? "ACCEPTED" : "REJECTED") << "\n";
  for (const std::string& reason : r.verdict.reasons) std::cout << "  - " << reason << "\n";
}

// The chosen session of the recording, as the solver service would have received it.
calibration::SampleSet recorded_sample_set(const SolveOptions& options) {
  std::unique_ptr<recording::McapReader> reader;
  wire::RecordedSessions sessions;
  try {
    reader = std::make_unique<recording::McapReader>(options.from);
    sessions = wire::read_recorded_sessions(*reader);
  } catch (const recording::McapError& e) {
    throw std::invalid_argument(e.what());  // not a sound recording: bad input
  }
  const wire::RecordedSession& session =
      wire::pick_recorded_session(sessions, options.robot, options.session, options.from);
  const std::size_t robot_sessions = sessions.by_robot.at(session.robot_id).size();
  std::cout << options.from << ": robot " << session.robot_id << ", session " << session.session_id << " ("
            << (options.session.empty() && robot_sessions > 1
                    ? "the latest of " + std::to_string(robot_sessions) + ", "
                    : std::string())
            << session.samples.size() << " samples";
  if (session.messages > session.samples.size()) {
    std::cout << "; " << session.messages - session.samples.size() << " repeated samples ignored";
  }
  std::cout << ")\n";
  return wire::to_sample_set(session);
}

// The samples of whichever source was given: a samples file, a stored session or a recording.
calibration::SampleSet chosen_samples(const SolveOptions& options) {
  if (!options.samples.empty()) return calibration::read_samples_file(options.samples);
  if (!options.session_dir.empty()) return station::read_session_samples(options.session_dir);
  return recorded_sample_set(options);
}

int run_solve(const SolveOptions& options) {
  const int sources = (options.samples.empty() ? 0 : 1) + (options.session_dir.empty() ? 0 : 1) +
                      (options.from.empty() ? 0 : 1);
  if (sources != 1) {
    throw std::invalid_argument("give one of --samples FILE, --session-dir DIR or --from FILE.mcap");
  }
  calibration::CalibrationSettings settings = calibration::load_settings(options.config);
  if (!options.diff.empty()) settings.diff = calibration::diff_mode_from_name(options.diff);
  if (!options.residual.empty())
    settings.corner_residual = calibration::corner_residual_from_name(options.residual);
  if (options.max_starts < 0) throw std::invalid_argument("--max-starts must be >= 1");
  if (options.max_starts > 0) settings.max_starts = options.max_starts;
  const calibration::CalibrationSetup setup =
      calibration::CalibrationSetup::load(options.urdf, options.cameras, options.board);
  const calibration::SampleSet samples = chosen_samples(options);
  const calibration::CalibrationResult result = calibration::calibrate_with_backlash(
      setup, samples, settings, calibration::default_backlash_settings());
  print_table(result);
  if (!options.json_out.empty()) {
    std::ofstream out(options.json_out);
    if (!out) throw std::runtime_error("cannot write '" + options.json_out + "'");
    out << calibration::result_json(result) << "\n";
    std::cout << "result: " << options.json_out << "\n";
  }
  if (!options.export_dir.empty()) {
    const calibration::ExportPaths paths =
        calibration::write_exports(options.export_dir, setup.model, result);
    std::cout << "exports: " << paths.urdf << ", " << paths.joint_cfg << ", " << paths.camera_cfg << ", "
              << paths.yaml << "\n";
  }
  return result.verdict.accepted ? kOk : kFailed;
}

}  // namespace

void add_solve_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand("solve", "Calibrate joint offsets and camera rotations from samples");
  CLI::Option* samples =
      cmd->add_option("--samples", options->samples, "Samples file (JSON, naoloop-calibration-samples)");
  CLI::Option* from = cmd->add_option("--from", options->from,
                                      "Recording (MCAP): solve a session of its calibration samples again")
                          ->check(CLI::ExistingFile)
                          ->excludes(samples);
  cmd->add_option(
         "--session-dir", options->session_dir,
         "A session the station stored (<station_dir>/sessions/<robot>/<session>): solve its samples")
      ->excludes(samples)
      ->excludes(from);
  cmd->add_option("--robot", options->robot, "With --from: the robot (needed if the recording holds several)")
      ->needs(from);
  cmd->add_option("--session", options->session, "With --from: the session (default: the robot's latest)")
      ->needs(from);
  cmd->add_option("--diff", options->diff, "Derivatives: auto (exact) or numeric (central differences)")
      ->check(CLI::IsMember({"auto", "numeric"}));
  cmd->add_option("--residual", options->residual, "Corner residual: image (pixels) or ground (mm)")
      ->check(CLI::IsMember({"image", "ground"}));
  cmd->add_option("--json", options->json_out, "Write the full result as JSON to this file");
  cmd->add_option(
      "--export-dir", options->export_dir,
      "Write nao_calibrated.urdf, jointCalibration.cfg, cameraCalibration.cfg, calibration.yaml here");
  cmd->add_option("--config", options->config, "Calibration settings (YAML)");
  cmd->add_option("--urdf", options->urdf, "Robot model (URDF)");
  cmd->add_option("--cameras", options->cameras, "Camera intrinsics (YAML)");
  cmd->add_option("--board", options->board, "Marker definition (YAML)");
  cmd->add_option("--max-starts", options->max_starts, "Override the settings' number of starts");
  cmd->callback([options, &exit_code] { exit_code = run_solve(*options); });
}

}  // namespace naoloop::cli
