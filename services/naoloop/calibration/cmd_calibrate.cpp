// naoloop calibrate --robot ID: calibrates a robot over DDS from the station (see calibration_session.h).
#include <fstream>
#include <iostream>

#include "calibration/station/backlash_runs.h"
#include "calibration/station/calibration_session.h"
#include "calibration/station/session_output.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/json_codec.h"
#include "platform/util/cli_validators.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::cli {
namespace {

struct CalibrateOptions {
  dds::DdsFlags dds;
  station::SessionOptions session;
  std::string pose_file;
  std::string json_out;
  bool keep_images = false;
  std::string report_dir;
  bool backlash = false;  // revisit poses from above: each joint's play measured (wear list)
};

int run_calibrate(CalibrateOptions& o) {
  util::install_shutdown_handlers();
  const auto setup = calibration::CalibrationSetup::load_default();
  if (o.pose_file.empty()) o.pose_file = pose_planning::default_pose_file();
  // Camera images cross the link only when something needs them (raw 640x480 at 5 Hz per camera
  // is about 5.5 MB/s): the report, or --keep-images to store them with the session.
  o.session.keep_images = o.keep_images || !o.report_dir.empty();
  o.session.poses = station::load_pose_plan(setup, o.pose_file);
  if (o.backlash) o.session.poses = station::plan_with_backlash(setup, o.session.poses, std::cerr);
  o.session.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  dds::Participant participant(o.dds.resolve(), "naoloop-calibrate");
  station::SessionOutcome outcome;
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM: the session aborts
  try {
    outcome = station::run_calibration_session(participant, o.session, stop);
  } catch (const station::SessionInterrupted&) {
    std::cerr << "naoloop calibrate: interrupted; the robot returns to its standing pose. Continue with "
                 "--resume.\n";
    return kInterrupted;
  }
  station::print_result_table(std::cout, outcome.result);
  station::print_backlash_table(std::cout, outcome.result,
                                calibration::default_backlash_settings().wear_threshold_rad);
  std::cout << "session " << outcome.session_id << ": " << outcome.samples << " samples (" << outcome.retaken
            << " retaken) in " << outcome.wall_s << " s"
            << (o.session.apply ? (outcome.applied ? "; offsets applied" : "; offsets NOT applied") : "")
            << "\n";
  if (!o.report_dir.empty()) {
    try {
      const auto figures = station::write_session_report(o.report_dir, setup, outcome, o.session.robot_id);
      std::cout << "report: " << figures.index_html << " (" << outcome.images << " of " << outcome.samples
                << " samples with their image; rms " << figures.rms_before_px << " px before, "
                << figures.rms_after_px << " px after)\n";
    } catch (const std::exception& e) {
      std::cerr << "naoloop calibrate: cannot write the report into " << o.report_dir << ": " << e.what()
                << "\n";
      return kFailed;
    }
  }
  if (!o.json_out.empty()) {
    nlohmann::ordered_json doc = {
        {"session_id", outcome.session_id}, {"samples", outcome.samples},
        {"retaken", outcome.retaken},       {"applied", outcome.applied},
        {"wall_s", outcome.wall_s},         {"result", dds::to_json(outcome.result)}};
    std::ofstream(o.json_out) << doc.dump(2) << "\n";
  }
  return outcome.result.accepted() ? kOk : kFailed;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand("calibrate", "calibrate a robot over DDS: poses, samples, solve, offsets");
  cmd->add_option("--robot", o->session.robot_id, "robot id")->required()->check(util::safe_name_validator());
  cmd->add_option("--poses", o->pose_file, "pose file (default: config/calibration/poses.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--apply", o->session.apply, "publish an accepted result as the robot's offsets");
  cmd->add_flag("--resume", o->session.resume, "continue the robot's latest session with its stored samples");
  cmd->add_option("--station-dir", o->session.station_dir,
                  "sessions and offsets archive (default: ~/.naoloop/station)");
  cmd->add_option(
      "--station-id", o->session.station_id,
      "this station's identity, as given to its naoloop-calibration-solver (default: $NAOLOOP_STATION_ID "
      "or the host name); another station's solver ignores the session");
  cmd->add_option("--json", o->json_out, "write the result as JSON to this file");
  cmd->add_option("--report", o->report_dir,
                  "write an HTML report into this directory: each sample's image with its detected and "
                  "predicted corners, residuals, parameters");
  cmd->add_flag("--backlash,--measure-backlash", o->backlash,
                "revisit the planned poses with every joint approaching from above and measure each joint's "
                "play (backlash half-width with its std; joints above config/calibration/backlash.yaml "
                "wear_threshold_deg are flagged worn)");
  cmd->add_flag("--keep-images", o->keep_images,
                "receive the robot's camera images and store each sample's image with the session "
                "(always on with --report; otherwise off to spare the link)");
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_calibrate(*o); });
}

}  // namespace naoloop::cli
