// naoloop demo: the main job. Starts a simulated robot (sensing and marker detection processes) and
// the station (solver process and this front end) on this machine, calibrates the robot over DDS,
// applies the offsets, and prints the hidden truth against the estimate for every parameter.
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "backlash_cli.h"
#include "calibration/core/ground_projection.h"
#include "calibration/rig/template_robot.h"
#include "calibration/station/calibration_session.h"
#include "command.h"
#include "demo_lola.h"
#include "executable_dir.h"
#include "platform/dds/cli_options.h"
#include "platform/security/team_pki.h"
#include "platform/util/child_process.h"
#include "platform/util/child_watch.h"
#include "platform/util/cli_validators.h"
#include "platform/util/config_dir.h"
#include "platform/util/shutdown_signal.h"
#include "platform/util/stop_on_signal.h"
#include "station_cli.h"

namespace naoloop::cli {
namespace {

namespace fs = std::filesystem;

struct DemoOptions {
  dds::DdsFlags dds;
  std::string robot = "nao-1";
  std::uint64_t seed = 1;
  std::string pose_file;
  std::string work_dir;  // empty: a fresh temporary directory
  std::string json_out;
  std::string report_dir;  // --report: HTML report of the session
  std::string image_size = "640x480";
  bool keep = false;
  double backlash_deg = 0.0;      // 0.15 shows the effect of backlash (the note in README.md)
  std::string record_file;        // empty: no recording
  bool measure_backlash = false;  // revisit poses from above and estimate each joint's play
  std::string robot_io = "sim";   // lola: the robot side behind a fake LoLA (demo_lola.h)
  bool secure = false;            // DDS Security: --security DIR, or a team PKI made in the work directory
};

// `naoloop record` of every topic on the demo's domain, from before the robot starts until after
// the result; stop() ends it with SIGINT so the file is complete.
class DemoRecording {
 public:
  DemoRecording(const std::string& bin, const std::string& file, const std::vector<std::string>& dds_args)
      : file_(file) {
    if (file_.empty()) return;
    std::vector<std::string> args = {bin + "/naoloop", "record", "-o", file_};
    args.insert(args.end(), dds_args.begin(), dds_args.end());
    recorder_ = std::make_unique<util::ChildProcess>(args, true);
    const auto line = recorder_->read_line(std::chrono::seconds(15));  // "recording N topics to FILE"
    if (!line || line->rfind("recording", 0) != 0) {
      throw std::runtime_error("naoloop record did not start (recording to " + file_ + ")");
    }
    std::cout << "  " << *line << "\n";
  }
  ~DemoRecording() { stop(); }  // also when the demo fails or is interrupted
  void watch_by(util::ChildWatch& watch) {
    if (recorder_) watch.add("naoloop record", *recorder_);
  }
  DemoRecording(const DemoRecording&) = delete;
  DemoRecording& operator=(const DemoRecording&) = delete;

  void stop() {
    if (!recorder_) return;
    const int status = recorder_->stop(SIGINT, std::chrono::seconds(30));
    recorder_.reset();
    if (status != 0) {
      std::cerr << "naoloop demo: the recorder ended with status " << status << "; " << file_
                << ".part may need `naoloop bag recover`\n";
    } else {
      std::error_code ignored;
      const auto bytes = fs::file_size(file_, ignored);
      std::cout << std::fixed << std::setprecision(1)
                << "recording: " << fs::absolute(file_, ignored).string() << " ("
                << static_cast<double>(bytes) / 1e6 << " MB; `naoloop bag info " << file_ << "`)\n";
    }
  }

 private:
  std::string file_;
  std::unique_ptr<util::ChildProcess> recorder_;
};

int run_demo(DemoOptions& o) {
  util::install_shutdown_handlers();
  dds::DdsOptions dds_options = o.dds.resolve();
  const auto setup = calibration::CalibrationSetup::load_default();
  // The dense set by default: the planned minimal set is observable, but leaves some joint offsets'
  // standard deviations above the acceptance limit (see config/calibration/poses.yaml).
  auto plan = load_pose_plan(
      setup, o.pose_file.empty() ? util::config_path("calibration/poses_dense.yaml") : o.pose_file);
  if (o.measure_backlash) plan = plan_with_backlash(setup, plan, std::cout);
  const fs::path work = o.work_dir.empty()
                            ? fs::temp_directory_path() / ("naoloop-demo-" + std::to_string(::getpid()))
                            : fs::path(o.work_dir);
  fs::create_directories(work);
  const std::string truth_file = (work / "robot-truth.yaml").string();
  const std::string width = o.image_size.substr(0, o.image_size.find('x'));
  const std::string height = o.image_size.substr(o.image_size.find('x') + 1);
  std::vector<std::string> dds_args = {"--domain", std::to_string(dds_options.domain_id), "--dds-profile",
                                       dds_options.profile};
  if (!dds_options.discovery_server.empty()) {
    dds_args.insert(dds_args.end(), {"--discovery-server", dds_options.discovery_server});
  }
  // --secure: every process with its identity of the team PKI (--security DIR, else one made here).
  const bool secure = o.secure || !dds_options.security_dir.empty();
  const std::string station_identity =
      dds_options.security_identity.empty() ? "demo-station" : dds_options.security_identity;
  if (secure && dds_options.security_dir.empty()) {
    dds_options.security_dir = (work / "security").string();
    security::make_run_team(dds_options.security_dir, {o.robot}, station_identity);
  }
  dds_options.security_identity = station_identity;  // the front end's participant and the recorder
  if (secure) dds_args.insert(dds_args.end(), {"--security", dds_options.security_dir});
  auto with_dds = [&](std::vector<std::string> args, const std::string& identity = "") {
    args.insert(args.end(), dds_args.begin(), dds_args.end());
    if (secure)
      args.insert(args.end(), {"--security-identity", identity.empty() ? station_identity : identity});
    return args;
  };
  std::cout << "naoloop demo: robot '" << o.robot << "' (simulated, seed " << o.seed
            << ") and the station on DDS domain " << dds_options.domain_id << " (profile "
            << dds_options.profile << (secure ? ", DDS Security on: " + dds_options.security_dir : "")
            << "); work directory " << work << "\n";
  const std::string bin = executable_dir();
  DemoRecording recording(bin, o.record_file, with_dds({}));
  std::vector<std::string> sensing_args = {bin + "/naoloop-sensing",
                                           "--robot",
                                           o.robot,
                                           "--seed",
                                           std::to_string(o.seed),
                                           "--truth-out",
                                           truth_file,
                                           "--config-dir",
                                           (work / "robot").string(),
                                           "--image-width",
                                           width,
                                           "--image-height",
                                           height,
                                           "--backlash-deg",
                                           std::to_string(o.backlash_deg)};
  // --robot-io lola: the fake LoLA is the robot (and its cameras); the sensing service talks LoLA.
  std::unique_ptr<util::ChildProcess> fake_lola;
  LolaDemoSide lola_side;
  if (o.robot_io == "lola") {
    lola_side =
        lola_demo_side(bin, o.robot, o.seed, truth_file, work.string(), width, height, o.backlash_deg);
    fake_lola = std::make_unique<util::ChildProcess>(with_dds(lola_side.fake_args, o.robot), false);
    sensing_args = lola_side.sensing_args;
  }
  util::ChildProcess sensing(with_dds(sensing_args, o.robot), false);
  util::ChildProcess detection(with_dds({bin + "/naoloop-marker-detection", "--robot", o.robot}, o.robot),
                               false);
  util::ChildProcess solver(with_dds({bin + "/naoloop-calibration-solver", "--station-dir",
                                      (work / "station").string(), "--station-id", "demo-station"}),
                            false);
  // A child that dies ends the session at once, naming it, instead of the session's timeouts.
  util::ChildWatch watch;
  watch.add("naoloop-sensing", sensing);
  watch.add("naoloop-marker-detection", detection);
  watch.add("naoloop-calibration-solver", solver);
  recording.watch_by(watch);
  if (fake_lola) watch.add("naoloop fake-lola", *fake_lola);
  dds::Participant participant(dds_options, "naoloop-demo");
  station::SessionOptions session;
  session.robot_id = o.robot;
  session.poses = plan;
  session.apply = true;
  session.keep_images = !o.report_dir.empty();  // only the report draws on them
  session.station_dir = (work / "station").string();
  session.station_id = "demo-station";  // the solver's --station-id above
  session.progress = [](const std::string& line) { std::cout << "  " << line << "\n" << std::flush; };
  session.check = [&watch] {
    if (auto ended = watch.first_ended()) throw util::ChildEnded(*ended);
  };
  station::SessionOutcome outcome;
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM: the session aborts
  try {
    outcome = station::run_calibration_session(participant, session, stop);
  } catch (const station::SessionInterrupted&) {
    std::cerr << "naoloop demo: interrupted\n";
    return kInterrupted;
  } catch (const util::ChildEnded& e) {
    std::cerr << "naoloop demo: " << e.what() << " during the session; stopping the other processes\n";
    for (auto* child : {&sensing, &detection, &solver}) {
      if (child->running()) ::kill(child->pid(), SIGTERM);  // all at once, then each waited for
    }
    for (auto* child : {&sensing, &detection, &solver}) child->stop();
    if (fake_lola) fake_lola->stop();
    recording.stop();
    return kFailed;
  }

  // Only now, after the calibration, the test rig's truth is read for the comparison.
  const calibration::ParamVector truth = rig::load_hidden_parameters(truth_file);
  // With backlash measured, the offsets are those of the working stance's backlash state: judged
  // against the truth in that state, and in the opposite one.
  const calibration::BacklashVector true_play = true_backlash(truth_file);
  const auto truth_working = o.measure_backlash ? offsets_in_state(setup, truth, true_play, +1) : truth;
  calibration::ParamVector estimate{};
  std::vector<double> truth_in_order;
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (const auto& p : outcome.result.parameters()) {
    const auto index = calibration::param_from_name(p.name());
    const double t = index ? truth_working[*index] : 0.0;
    if (index) estimate[*index] = p.value_rad();
    truth_in_order.push_back(t);
    if (!index) continue;  // a joint's play ("Backlash/J"): the backlash list
    params.push_back({{"name", p.name()},
                      {"true_deg", t * 180.0 / M_PI},
                      {"estimated_deg", p.value_rad() * 180.0 / M_PI},
                      {"sigma_deg", p.stddev_rad() * 180.0 / M_PI}});
  }
  std::cout << "\n";
  print_result_table(std::cout, outcome.result, &truth_in_order);
  kinematics::FeetPlacement feet;
  const auto ground = calibration::ground_projection_errors(setup, feet, kinematics::CameraId::kTop,
                                                            truth_working, estimate, {1.0, 3.0});
  const auto ground_opposite = calibration::ground_projection_errors(
      setup, feet, kinematics::CameraId::kTop, offsets_in_state(setup, truth, true_play, -1), estimate,
      {1.0, 3.0});
  if (o.measure_backlash) {
    print_backlash_table(std::cout, outcome.result,
                         calibration::default_backlash_settings().wear_threshold_rad, &true_play);
  }
  std::cout << std::fixed << std::setprecision(1) << "top camera ground error"
            << (o.measure_backlash ? " (working stance's backlash state)" : "") << ": "
            << ground[0].error_m * 1000 << " mm at 1 m, " << ground[1].error_m * 1000 << " mm at 3 m\n";
  if (o.measure_backlash) {
    std::cout << "top camera ground error (opposite backlash state): " << ground_opposite[0].error_m * 1000
              << " mm at 1 m, " << ground_opposite[1].error_m * 1000 << " mm at 3 m\n";
  }
  std::cout << std::setprecision(1) << "calibrated over DDS in " << outcome.wall_s
            << " s: " << outcome.samples << " samples from " << plan.size() << " poses (" << outcome.retaken
            << " retaken); offsets " << (outcome.applied ? "applied on the robot" : "NOT applied") << "\n";
  bool report_failed = false;
  if (!o.report_dir.empty()) {
    report::ReportOptions report_options;
    report_options.title =
        "Calibration report: simulated robot " + o.robot + " (seed " + std::to_string(o.seed) + ")";
    report_options.truth_rad = truth_working;
    if (o.measure_backlash) report_options.backlash_truth_rad = true_play;
    for (const auto camera : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
      const auto before = calibration::ground_projection_errors(setup, feet, camera, truth_working,
                                                                outcome.before_rad, {1.0, 3.0});
      const auto after =
          calibration::ground_projection_errors(setup, feet, camera, truth_working, estimate, {1.0, 3.0});
      for (std::size_t k = 0; k < after.size(); ++k) {
        report_options.ground.push_back(
            {kinematics::camera_name(camera), after[k].distance_m, before[k].error_m, after[k].error_m});
      }
    }
    try {
      const auto figures = write_session_report(o.report_dir, setup, outcome, o.robot, report_options);
      std::cout << "report: " << figures.index_html << " (" << outcome.images << " of " << outcome.samples
                << " samples with their image)\n";
    } catch (const std::exception& e) {
      std::cerr << "naoloop demo: cannot write the report into " << o.report_dir << ": " << e.what() << "\n";
      report_failed = true;
    }
  }
  std::optional<LolaDemoCounts> lola_counts;
  if (fake_lola) {  // the sensing service lowers the robot and ends, then the fake writes its counts
    sensing.stop(SIGTERM, std::chrono::seconds(10));
    fake_lola->stop(SIGTERM, std::chrono::seconds(10));
    lola_counts = read_lola_demo_counts(lola_side.stats_file);
    std::cout << "LoLA: " << lola_counts->cycles << " cycles answered by the sensing service, "
              << lola_counts->missed << " missed\n";
  }
  if (!o.json_out.empty()) {
    nlohmann::ordered_json doc = {
        {"params", params},
        {"ground_error_mm", {{"1m", ground[0].error_m * 1000}, {"3m", ground[1].error_m * 1000}}},
        {"rms_reprojection_px", outcome.result.rms_reprojection_px()},
        {"poses", plan.size()},
        {"samples", outcome.samples},
        {"retaken", outcome.retaken},
        {"accepted", outcome.result.accepted()},
        {"applied", outcome.applied},
        {"wall_s", outcome.wall_s},
        {"secure", secure}};
    if (o.measure_backlash) {
      doc["backlash"] = backlash_json(outcome.result, true_play);
      doc["ground_error_opposite_mm"] = {{"1m", ground_opposite[0].error_m * 1000},
                                         {"3m", ground_opposite[1].error_m * 1000}};
    }
    if (lola_counts) {
      doc["lola_cycles"] = lola_counts->cycles;
      doc["lola_missed_cycles"] = lola_counts->missed;
    }
    std::ofstream(o.json_out) << doc.dump(2) << "\n";
  }
  recording.stop();
  sensing.stop();
  detection.stop();
  solver.stop();
  if (o.work_dir.empty() && !o.keep) fs::remove_all(work);
  return outcome.result.accepted() && outcome.applied && !report_failed ? kOk : kFailed;
}

void add_demo_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DemoOptions>();
  auto* cmd =
      app.add_subcommand("demo", "the main job: calibrate a simulated robot over DDS on this machine");
  cmd->add_option("--robot", o->robot, "robot id of the simulated robot")->check(util::safe_name_validator());
  cmd->add_option("--seed", o->seed, "seed of the simulated robot (its hidden offsets and noise)");
  cmd->add_option("--poses", o->pose_file, "pose file (default: config/calibration/poses_dense.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--image-size", o->image_size, "camera images")
      ->check(CLI::IsMember({"320x240", "640x480", "1280x960"}));
  cmd->add_option("--work-dir", o->work_dir,
                  "keep the robot's and the station's files here (default: temporary)");
  cmd->add_flag("--keep", o->keep, "keep the temporary work directory");
  cmd->add_option(
         "--backlash-deg", o->backlash_deg,
         "the simulated robot's joint backlash (hysteresis half-width; 0.15 is typical of a used NAO)")
      ->check(CLI::Range(0.0, 2.0));
  cmd->add_flag("--measure-backlash", o->measure_backlash,
                "revisit the planned poses from above and estimate each joint's play; ground errors then in "
                "the working stance's backlash state and the opposite one");
  cmd->add_option("--json", o->json_out, "write truth, estimates and figures as JSON to this file");
  cmd->add_option("--record", o->record_file,
                  "record every topic of the demo into this MCAP file (naoloop record)");
  cmd->add_option("--report", o->report_dir,
                  "write the session's HTML report with figures into this directory");
  cmd->add_option("--robot-io", o->robot_io,
                  "sim: the sensing service simulates the robot; lola: the robot behind a fake LoLA socket "
                  "(naoloop fake-lola --sim), the sensing service on its LoLA backend")
      ->check(CLI::IsMember({"sim", "lola"}));
  cmd->add_flag("--secure", o->secure,
                "DDS Security on: a team PKI made for the run in the work directory, or --security DIR "
                "(identities: the robot id and demo-station, or --security-identity)");
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_demo(*o); });
}

}  // namespace

NAOLOOP_REGISTER_COMMAND(demo, add_demo_command);

}  // namespace naoloop::cli
