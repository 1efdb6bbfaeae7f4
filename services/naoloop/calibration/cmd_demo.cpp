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

#include "calibration/core/ground_projection.h"
#include "calibration/demo_truth.h"
#include "calibration/rig/template_robot.h"
#include "calibration/station/backlash_runs.h"
#include "calibration/station/calibration_session.h"
#include "calibration/station/session_output.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/launch/executable_dir.h"
#include "platform/launch/run_recording.h"
#include "platform/launch/service_launch.h"
#include "platform/security/team_pki.h"
#include "platform/util/child_process.h"
#include "platform/util/child_watch.h"
#include "platform/util/cli_validators.h"
#include "platform/util/config_dir.h"
#include "platform/util/stop_on_signal.h"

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
  std::string robot_io = "sim";   // lola: the robot side behind a fake LoLA (fake_lola_launch)
  bool secure = false;            // DDS Security: --security DIR, or a team PKI made in the work directory
};

// What the phases of a demo share: its options, DDS and security, the work directory and its files.
struct DemoRun {
  DemoRun(const DemoOptions& options, dds::DdsOptions dds) : o(options), dds_options(std::move(dds)) {}

  const DemoOptions& o;
  dds::DdsOptions dds_options;
  bool secure = false;
  std::string station_identity;
  fs::path work;
  std::string truth_file;
  std::string width, height;  // of the camera images, as text

  // The DDS flags of a child; with security on, its identity (default: the station's).
  launch::ChildDds child_dds(const std::string& identity = "") const {
    const auto dds = launch::ChildDds::from(dds_options);
    return secure ? dds.secured(dds_options.security_dir, identity.empty() ? station_identity : identity)
                  : dds;
  }
};

// The work directory, the team PKI with --secure, and the line that says what runs where.
DemoRun prepare_demo_run(const DemoOptions& o, dds::DdsOptions dds_options) {
  DemoRun run(o, std::move(dds_options));
  run.work = o.work_dir.empty() ? fs::temp_directory_path() / ("naoloop-demo-" + std::to_string(::getpid()))
                                : fs::path(o.work_dir);
  fs::create_directories(run.work);
  run.truth_file = (run.work / "robot-truth.yaml").string();
  run.width = o.image_size.substr(0, o.image_size.find('x'));
  run.height = o.image_size.substr(o.image_size.find('x') + 1);
  // --secure: every process with its identity of the team PKI (--security DIR, else one made here).
  auto& dds = run.dds_options;
  run.secure = o.secure || !dds.security_dir.empty();
  run.station_identity = dds.security_identity.empty() ? "demo-station" : dds.security_identity;
  if (run.secure && dds.security_dir.empty()) {
    dds.security_dir = (run.work / "security").string();
    security::make_run_team(dds.security_dir, {o.robot}, run.station_identity);
  }
  dds.security_identity = run.station_identity;  // the front end's participant and the recorder
  std::cout << "naoloop demo: robot '" << o.robot << "' (simulated, seed " << o.seed
            << ") and the station on DDS domain " << dds.domain_id << " (profile " << dds.profile
            << (run.secure ? ", DDS Security on: " + dds.security_dir : "") << "); work directory "
            << run.work << "\n";
  return run;
}

// The robot side: naoloop-sensing simulating the robot, or (--robot-io lola) behind a fake LoLA.
launch::SensingLaunch sensing_launch(const DemoRun& run) {
  launch::SensingLaunch sensing;
  sensing.robot = run.o.robot;
  sensing.config_dir = (run.work / "robot").string();
  if (run.o.robot_io == "lola") {
    sensing.backend = "lola";
    sensing.lola_socket = (run.work / "robocup").string();
    sensing.loop_stats_out = (run.work / "sensing-lola.json").string();
  } else {
    sensing.seed = run.o.seed;
    sensing.truth_out = run.truth_file;
    sensing.image_width = run.width;
    sensing.image_height = run.height;
    sensing.backlash_deg = run.o.backlash_deg;
  }
  sensing.dds = run.child_dds(run.o.robot);
  return sensing;
}

// --robot-io lola: `naoloop fake-lola --sim` is the robot (the calibration template's robot with
// hidden offsets; it renders and publishes the camera images from its true pose and writes the test
// rig's truth); the sensing service talks LoLA to it without cameras, as on a NAO V6. The station
// sees neither the truth nor the fake.
launch::FakeLolaLaunch fake_lola_launch(const DemoRun& run) {
  launch::FakeLolaLaunch fake;
  fake.socket = (run.work / "robocup").string();
  fake.sim = true;
  fake.robot = run.o.robot;
  fake.body_id = run.o.robot;
  fake.seed = run.o.seed;
  fake.truth_out = run.truth_file;
  fake.image_width = run.width;
  fake.image_height = run.height;
  fake.backlash_deg = run.o.backlash_deg;
  fake.stats_out = (run.work / "fake-lola.json").string();
  fake.record_out = (run.work / "lola-answers.msgpack").string();
  fake.dds = run.child_dds(run.o.robot);
  return fake;
}

// The demo's processes, started in this order: the recording, the fake LoLA (--robot-io lola), the
// sensing service, marker detection and the solver; a child that dies ends the session at once,
// naming it, instead of the session's timeouts.
class DemoProcesses {
 public:
  DemoProcesses(const DemoRun& run, const std::string& bin)
      : recording_("naoloop demo", bin, run.o.record_file, run.child_dds()),
        fake_lola_(run.o.robot_io == "lola"
                       ? std::make_unique<util::ChildProcess>(fake_lola_launch(run).argv(bin), false)
                       : nullptr),
        sensing_(sensing_launch(run).argv(bin), false),
        detection_(launch::MarkerDetectionLaunch{run.o.robot, run.child_dds(run.o.robot)}.argv(bin), false),
        solver_(
            launch::CalibrationSolverLaunch{(run.work / "station").string(), "demo-station", run.child_dds()}
                .argv(bin),
            false),
        lola_stats_file_((run.work / "fake-lola.json").string()) {
    watch_.add("naoloop-sensing", sensing_);
    watch_.add("naoloop-marker-detection", detection_);
    watch_.add("naoloop-calibration-solver", solver_);
    recording_.watch_by(watch_);
    if (fake_lola_) watch_.add("naoloop fake-lola", *fake_lola_);
  }

  // Throws util::ChildEnded when one of them has ended.
  void check() {
    if (auto ended = watch_.first_ended()) throw util::ChildEnded(*ended);
  }
  // After a child died: the others at once, then each waited for.
  void stop_after_failure() {
    for (auto* child : {&sensing_, &detection_, &solver_}) {
      if (child->running()) ::kill(child->pid(), SIGTERM);
    }
    for (auto* child : {&sensing_, &detection_, &solver_}) child->stop();
    if (fake_lola_) fake_lola_->stop();
    recording_.stop();
  }
  // --robot-io lola: the sensing service lowers the robot and ends, then the fake writes its counts
  // (frames sent to the answering sensing service, and of those unanswered before the next frame).
  std::optional<std::pair<std::uint64_t, std::uint64_t>> stop_lola() {
    if (!fake_lola_) return std::nullopt;
    sensing_.stop(SIGTERM, std::chrono::seconds(10));
    fake_lola_->stop(SIGTERM, std::chrono::seconds(10));
    std::ifstream in(lola_stats_file_);
    if (!in) throw std::runtime_error("the fake LoLA wrote no counts to " + lola_stats_file_);
    const auto doc = nlohmann::json::parse(in);
    const auto missed = doc.at("missed_cycles").get<std::uint64_t>();
    return std::make_pair(doc.at("answered").get<std::uint64_t>() + missed, missed);
  }
  void stop() {
    recording_.stop();
    sensing_.stop();
    detection_.stop();
    solver_.stop();
  }

 private:
  launch::RunRecording recording_;
  std::unique_ptr<util::ChildProcess> fake_lola_;
  util::ChildProcess sensing_;
  util::ChildProcess detection_;
  util::ChildProcess solver_;
  util::ChildWatch watch_;
  std::string lola_stats_file_;
};

// The hidden truth against the estimate, read from the test rig only after the calibration. With
// backlash measured, the offsets are those of the working stance's backlash state: judged against
// the truth in that state, and in the opposite one.
struct DemoComparison {
  calibration::ParamVector truth_working{};
  calibration::BacklashVector true_play{};
  calibration::ParamVector estimate{};
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  std::vector<calibration::GroundErrorPoint> ground, ground_opposite;
};

DemoComparison compare_with_truth(const calibration::CalibrationSetup& setup, const DemoRun& run,
                                  const station::SessionOutcome& outcome) {
  DemoComparison c;
  const calibration::ParamVector truth = rig::load_hidden_parameters(run.truth_file);
  c.true_play = true_backlash(run.truth_file);
  c.truth_working = run.o.measure_backlash ? offsets_in_state(setup, truth, c.true_play, +1) : truth;
  std::vector<double> truth_in_order;
  for (const auto& p : outcome.result.parameters()) {
    const auto index = calibration::param_from_name(p.name());
    const double t = index ? c.truth_working[*index] : 0.0;
    if (index) c.estimate[*index] = p.value_rad();
    truth_in_order.push_back(t);
    if (!index) continue;  // a joint's play ("Backlash/J"): the backlash list
    c.params.push_back({{"name", p.name()},
                        {"true_deg", t * 180.0 / M_PI},
                        {"estimated_deg", p.value_rad() * 180.0 / M_PI},
                        {"sigma_deg", p.stddev_rad() * 180.0 / M_PI}});
  }
  std::cout << "\n";
  station::print_result_table(std::cout, outcome.result, &truth_in_order);
  kinematics::FeetPlacement feet;
  c.ground = calibration::ground_projection_errors(setup, feet, kinematics::CameraId::kTop, c.truth_working,
                                                   c.estimate, {1.0, 3.0});
  c.ground_opposite = calibration::ground_projection_errors(setup, feet, kinematics::CameraId::kTop,
                                                            offsets_in_state(setup, truth, c.true_play, -1),
                                                            c.estimate, {1.0, 3.0});
  return c;
}

void print_comparison(const DemoOptions& o, const DemoComparison& c, const station::SessionOutcome& outcome,
                      std::size_t poses) {
  if (o.measure_backlash) {
    station::print_backlash_table(std::cout, outcome.result,
                                  calibration::default_backlash_settings().wear_threshold_rad, &c.true_play);
  }
  std::cout << std::fixed << std::setprecision(1) << "top camera ground error"
            << (o.measure_backlash ? " (working stance's backlash state)" : "") << ": "
            << c.ground[0].error_m * 1000 << " mm at 1 m, " << c.ground[1].error_m * 1000 << " mm at 3 m\n";
  if (o.measure_backlash) {
    std::cout << "top camera ground error (opposite backlash state): " << c.ground_opposite[0].error_m * 1000
              << " mm at 1 m, " << c.ground_opposite[1].error_m * 1000 << " mm at 3 m\n";
  }
  std::cout << std::setprecision(1) << "calibrated over DDS in " << outcome.wall_s
            << " s: " << outcome.samples << " samples from " << poses << " poses (" << outcome.retaken
            << " retaken); offsets " << (outcome.applied ? "applied on the robot" : "NOT applied") << "\n";
}

// --report: the session's HTML report with the truth and both cameras' ground errors; false when it
// cannot be written.
bool write_demo_report(const calibration::CalibrationSetup& setup, const DemoOptions& o,
                       const DemoComparison& c, const station::SessionOutcome& outcome) {
  report::ReportOptions report_options;
  report_options.title =
      "Calibration report: simulated robot " + o.robot + " (seed " + std::to_string(o.seed) + ")";
  report_options.truth_rad = c.truth_working;
  if (o.measure_backlash) report_options.backlash_truth_rad = c.true_play;
  kinematics::FeetPlacement feet;
  for (const auto camera : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
    const auto before = calibration::ground_projection_errors(setup, feet, camera, c.truth_working,
                                                              outcome.before_rad, {1.0, 3.0});
    const auto after =
        calibration::ground_projection_errors(setup, feet, camera, c.truth_working, c.estimate, {1.0, 3.0});
    for (std::size_t k = 0; k < after.size(); ++k) {
      report_options.ground.push_back(
          {kinematics::camera_name(camera), after[k].distance_m, before[k].error_m, after[k].error_m});
    }
  }
  try {
    const auto figures = station::write_session_report(o.report_dir, setup, outcome, o.robot, report_options);
    std::cout << "report: " << figures.index_html << " (" << outcome.images << " of " << outcome.samples
              << " samples with their image)\n";
    return true;
  } catch (const std::exception& e) {
    std::cerr << "naoloop demo: cannot write the report into " << o.report_dir << ": " << e.what() << "\n";
    return false;
  }
}

void write_demo_json(const DemoRun& run, const DemoComparison& c, const station::SessionOutcome& outcome,
                     std::size_t poses, const std::optional<std::pair<std::uint64_t, std::uint64_t>>& lola) {
  nlohmann::ordered_json doc = {
      {"params", c.params},
      {"ground_error_mm", {{"1m", c.ground[0].error_m * 1000}, {"3m", c.ground[1].error_m * 1000}}},
      {"rms_reprojection_px", outcome.result.rms_reprojection_px()},
      {"poses", poses},
      {"samples", outcome.samples},
      {"retaken", outcome.retaken},
      {"accepted", outcome.result.accepted()},
      {"applied", outcome.applied},
      {"wall_s", outcome.wall_s},
      {"secure", run.secure}};
  if (run.o.measure_backlash) {
    doc["backlash"] = station::backlash_json(outcome.result, c.true_play);
    doc["ground_error_opposite_mm"] = {{"1m", c.ground_opposite[0].error_m * 1000},
                                       {"3m", c.ground_opposite[1].error_m * 1000}};
  }
  if (lola) {
    doc["lola_cycles"] = lola->first;
    doc["lola_missed_cycles"] = lola->second;
  }
  std::ofstream(run.o.json_out) << doc.dump(2) << "\n";
}

int run_demo(DemoOptions& o) {
  util::install_shutdown_handlers();
  dds::DdsOptions dds_options = o.dds.resolve();
  const auto setup = calibration::CalibrationSetup::load_default();
  // The dense set by default: the planned minimal set is observable, but leaves some joint offsets'
  // standard deviations above the acceptance limit (see config/calibration/poses.yaml).
  auto plan = station::load_pose_plan(
      setup, o.pose_file.empty() ? util::config_path("calibration/poses_dense.yaml") : o.pose_file);
  if (o.measure_backlash) plan = station::plan_with_backlash(setup, plan, std::cout);
  const DemoRun run = prepare_demo_run(o, std::move(dds_options));
  DemoProcesses processes(run, launch::executable_dir());
  dds::Participant participant(run.dds_options, "naoloop-demo");
  station::SessionOptions session;
  session.robot_id = o.robot;
  session.poses = plan;
  session.apply = true;
  session.keep_images = !o.report_dir.empty();  // only the report draws on them
  session.station_dir = (run.work / "station").string();
  session.station_id = "demo-station";  // the solver's --station-id
  session.progress = [](const std::string& line) { std::cout << "  " << line << "\n" << std::flush; };
  session.check = [&processes] { processes.check(); };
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
    processes.stop_after_failure();
    return kFailed;
  }
  const DemoComparison comparison = compare_with_truth(setup, run, outcome);
  print_comparison(o, comparison, outcome, plan.size());
  const bool report_failed = !o.report_dir.empty() && !write_demo_report(setup, o, comparison, outcome);
  const auto lola_counts = processes.stop_lola();
  if (lola_counts) {
    std::cout << "LoLA: " << lola_counts->first << " cycles answered by the sensing service, "
              << lola_counts->second << " missed\n";
  }
  if (!o.json_out.empty()) write_demo_json(run, comparison, outcome, plan.size(), lola_counts);
  processes.stop();
  if (o.work_dir.empty() && !o.keep) fs::remove_all(run.work);
  return outcome.result.accepted() && outcome.applied && !report_failed ? kOk : kFailed;
}

}  // namespace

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

}  // namespace naoloop::cli
