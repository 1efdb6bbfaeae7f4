// naoloop demo-walk: a simulated NAO (naoloop-sensing --backend physics) stands up from the stance,
// walks in place, then forward, driven over DDS by naoloop-stability; then the test rig's ground
// truth says whether it stayed up and how far it went.
//
// Scenario (walk requests sent before the robot starts, each at its start cycle, so lockstep runs
// are reproducible): stand from cycle 0, walk in place from --stand-s, walk forward at --speed-mps
// from --stand-s + --in-place-s, until --seconds of simulated time.
// Before the loop, a raw Fast DDS round trip of the same payload is measured for comparison.
// --push-at-s T pushes the robot at cycle round(T x rate) (naoloop/push_command, push_sender.h),
// sent as soon as the robot's push reader is there (before its first frame); --record F records
// every topic of the run (naoloop record, from before the robot starts until after it stopped).
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "command.h"
#include "motion/stability_control/motion_loop_run.h"
#include "motion/stability_control/push_sender.h"
#include "motion/walk_engines/engine_factory.h"
#include "motion_commands.h"
#include "platform/dds/cli_options.h"
#include "platform/launch/executable_dir.h"
#include "platform/launch/run_recording.h"
#include "platform/launch/run_report.h"
#include "platform/launch/service_launch.h"
#include "platform/plot/plot.h"
#include "platform/plot/time_series.h"
#include "platform/util/child_process.h"
#include "platform/util/cli_validators.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::cli {
namespace {

namespace fs = std::filesystem;

struct DemoWalkOptions {
  dds::DdsFlags dds;
  std::string robot = "nao-1";
  double seconds = 20.0;
  double speed_mps = 0.2;
  double stand_s = 2.0;
  double in_place_s = 2.0;
  std::string clock = "realtime";
  std::uint64_t seed = 1;
  double rate_hz = 1.0 / 0.012;
  double floor_pitch_deg = 0.0;
  std::string controller = "torso_p";
  std::string engine = "walk2014";
  double raw_seconds = 3.0;
  std::string json_out;
  std::string record_file;
  std::string plot_file;
  std::string work_dir;
  bool keep = false;
  std::optional<double> push_at_s;  // a push at this simulated time
  double push_impulse_ns = 0.0;
  std::string push_direction = "front";
  double push_duration_s = 0.1;
};

// The commanded swing heights, from the stability service's state (for the plot).
struct CommandedHeights {
  std::mutex mutex;
  std::vector<double> cycle, left_m, right_m;
};

// --push-at-s: the push, checked against the run; nullopt without one.
std::optional<msg::PushCommand> planned_push(const DemoWalkOptions& o) {
  if (!o.push_at_s) return std::nullopt;
  if (!(*o.push_at_s > 0.0 && *o.push_at_s < o.seconds)) {
    throw util::InputError("--push-at-s", "", "must be within the run: (0, --seconds)");
  }
  stability_control::PushSpec spec;
  spec.robot = o.robot;
  spec.impulse_ns = o.push_impulse_ns;
  spec.direction = stability_control::parse_push_direction(o.push_direction, "--push-direction");
  spec.duration_s = o.push_duration_s;
  spec.start_cycle = static_cast<std::uint64_t>(std::llround(*o.push_at_s * o.rate_hz));
  return stability_control::make_push_command(spec, "--push-");
}

// The stability service, started once the scenario's walk requests are waiting for it; returns when
// it has them (nullptr once `stop` is requested: the service is stopped).
std::unique_ptr<util::ChildProcess> start_stability(const DemoWalkOptions& o,
                                                    const dds::DdsOptions& dds_options,
                                                    const std::string& bin,
                                                    stability_control::WalkRequestSender& requests,
                                                    const util::StopSignal& stop) {
  const auto in_place_cycle = static_cast<std::uint64_t>(std::llround(o.stand_s * o.rate_hz));
  const auto forward_cycle =
      in_place_cycle + static_cast<std::uint64_t>(std::llround(o.in_place_s * o.rate_hz));
  requests.send(1, 0, msg::MOTION_STAND, 0.0);
  requests.send(2, in_place_cycle, msg::MOTION_WALK, 0.0);
  requests.send(3, forward_cycle, msg::MOTION_WALK, o.speed_mps);
  launch::StabilityLaunch stability_launch;
  stability_launch.robot = o.robot;
  stability_launch.engine = o.engine;
  stability_launch.controller = o.controller;
  stability_launch.rate_hz = o.rate_hz;
  stability_launch.dds = launch::ChildDds::from(dds_options);
  auto stability = std::make_unique<util::ChildProcess>(stability_launch.argv(bin), false);
  auto stability_alive = [&stability] {
    if (!stability->running()) throw std::runtime_error("naoloop-stability " + stability->how_it_ended());
  };
  if (!requests.wait_delivered(30.0, stop, stability_alive)) {
    if (stop.requested()) return nullptr;
    throw std::runtime_error("naoloop-stability did not receive the walk requests within 30 s");
  }
  return stability;
}

launch::SensingLaunch physics_sensing(const DemoWalkOptions& o, const dds::DdsOptions& dds_options,
                                      const std::string& truth_file, const std::string& stats_file) {
  launch::SensingLaunch sensing;
  sensing.robot = o.robot;
  sensing.backend = "physics";
  sensing.clock = o.clock;
  sensing.rate_hz = o.rate_hz;
  sensing.seed = o.seed;
  sensing.duration_s = o.seconds;
  sensing.truth_out = truth_file;
  sensing.loop_stats_out = stats_file;
  if (o.floor_pitch_deg != 0.0) sensing.floor_pitch_deg = o.floor_pitch_deg;
  sensing.dds = launch::ChildDds::from(dds_options);
  return sensing;
}

// Waits for the sensing service to end its run, sending the push as soon as the robot's push reader
// is there. The sensing service's exit status, or the command's exit code when the run was cut short.
struct LoopEnd {
  std::optional<int> sensing_status;
  int exit_code = kOk;
};
LoopEnd wait_for_walk(const DemoWalkOptions& o, util::ChildProcess& sensing, util::ChildProcess& stability,
                      stability_control::PushSender& pusher, const std::optional<msg::PushCommand>& push,
                      bool& push_sent, const util::StopSignal& stop) {
  const double limit_s = (o.clock == "lockstep" ? 5.0 * o.seconds : o.seconds) + 60.0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (true) {
    if (const auto status = sensing.wait(std::chrono::milliseconds(push && !push_sent ? 10 : 200))) {
      return {status, kOk};
    }
    if (stop.requested()) {
      sensing.stop(SIGINT);
      stability.stop();
      return {std::nullopt, kInterrupted};
    }
    if (!stability.running()) {
      std::cerr << "naoloop demo-walk: naoloop-stability " << stability.how_it_ended() << "\n";
      sensing.stop();
      return {std::nullopt, kFailed};
    }
    if (push && !push_sent && pusher.robot_ready()) {
      msg::PushCommand sent = *push;
      if (!pusher.send(sent, 5.0)) throw std::runtime_error("the robot did not acknowledge the push");
      push_sent = true;
      std::cout << "  push sent: " << o.push_impulse_ns << " N s from the " << o.push_direction
                << " at cycle " << push->start_cycle() << " (" << *o.push_at_s << " s)\n"
                << std::flush;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      sensing.stop();
      stability.stop();
      throw std::runtime_error("naoloop-sensing did not finish within " + std::to_string(limit_s) + " s");
    }
  }
}

// What the run left: the test rig's truth and the sensing service's loop statistics.
struct WalkOutcome {
  nlohmann::json truth;
  nlohmann::json stats;
  double wall_s = 0.0;
  bool fell = false;
  double distance_m = 0.0;
};

void print_walk_outcome(const WalkOutcome& r) {
  const auto& latency = r.stats["latency_ms"];
  std::cout << std::fixed << std::setprecision(3) << (r.fell ? "FELL" : "stayed up");
  if (r.fell) std::cout << " at " << r.truth["fall_time_s"].get<double>() << " s";
  std::cout << "; walked " << r.distance_m << " m forward (" << r.truth.value("lateral_m", 0.0)
            << " m sideways) in " << r.truth.value("seconds", 0.0) << " s; model "
            << r.truth["model_mass_kg"].get<double>() << " kg\n";
  std::cout << "loop latency p50 " << latency["p50"].get<double>() << " ms, p99 "
            << latency["p99"].get<double>() << " ms, max " << latency["max"].get<double>() << " ms; missed "
            << r.stats["missed_cycles"].get<std::uint64_t>() << " of "
            << r.stats["cycles"].get<std::uint64_t>() << " cycles; wall " << std::setprecision(1) << r.wall_s
            << " s\n";
}

void write_walk_json(const DemoWalkOptions& o, const WalkOutcome& r,
                     const stability_control::RoundTripResult& raw,
                     const std::optional<msg::PushCommand>& push, bool push_sent) {
  const auto& latency = r.stats["latency_ms"];
  nlohmann::ordered_json doc = {
      {"fell", r.fell},
      {"fall_time_s", r.truth["fall_time_s"]},
      {"distance_m", r.distance_m},
      {"lateral_m", r.truth.value("lateral_m", 0.0)},
      {"seconds", r.truth.value("seconds", 0.0)},
      {"model_mass_kg", r.truth["model_mass_kg"]},
      {"loop_latency_ms", {{"p50", latency["p50"]}, {"p99", latency["p99"]}, {"max", latency["max"]}}},
      {"missed_cycles", r.stats["missed_cycles"]},
      {"cycles", r.stats["cycles"]},
      {"raw_dds_round_trip_ms",
       {{"p50", raw.latency_ms.p50}, {"p99", raw.latency_ms.p99}, {"max", raw.latency_ms.max}}},
      {"wall_s", r.wall_s},
      {"clock", o.clock},
      {"seed", o.seed},
      {"speed_mps", o.speed_mps},
      {"controller", o.controller},
      {"engine", o.engine},
      {"jitter_ms", r.stats["jitter_ms"]}};
  if (push) {
    doc["push"] = {{"at_s", *o.push_at_s},
                   {"start_cycle", push->start_cycle()},
                   {"impulse_ns", o.push_impulse_ns},
                   {"direction", o.push_direction},
                   {"duration_s", o.push_duration_s},
                   {"sent", push_sent}};
  }
  if (!o.record_file.empty()) doc["recording"] = o.record_file;
  std::ofstream(o.json_out) << doc.dump(2) << "\n";
}

// --plot: the torso angles and sole heights of the truth, and the commanded swing heights.
void write_walk_plot(const DemoWalkOptions& o, const WalkOutcome& r, CommandedHeights& commanded,
                     bool pushed) {
  plot::PlotSeries roll{"roll", cv::Scalar(230, 60, 0), {}, {}},
      pitch{"pitch", cv::Scalar(0, 0, 230), {}, {}};
  plot::PlotSeries left{"left sole", cv::Scalar(230, 60, 0), {}, {}},
      right{"right sole", cv::Scalar(0, 0, 230), {}, {}};
  for (const auto& s : r.truth["samples"]) {
    const double t = s["t_s"].get<double>();
    roll.t_s.push_back(t);
    roll.value.push_back(s["roll_rad"].get<double>() * 180.0 / M_PI);
    pitch.t_s.push_back(t);
    pitch.value.push_back(s["pitch_rad"].get<double>() * 180.0 / M_PI);
    left.t_s.push_back(t);
    left.value.push_back(s["left_sole_m"].get<double>() * 1000.0);
    right.t_s.push_back(t);
    right.value.push_back(s["right_sole_m"].get<double>() * 1000.0);
  }
  plot::PlotSeries left_cmd{"left commanded", cv::Scalar(240, 170, 120), {}, {}};
  plot::PlotSeries right_cmd{"right commanded", cv::Scalar(120, 120, 240), {}, {}};
  {
    std::lock_guard<std::mutex> lock(commanded.mutex);
    const double cycle_s = r.truth["cycle_s"].get<double>();
    for (std::size_t i = 0; i < commanded.cycle.size(); ++i) {
      left_cmd.t_s.push_back(commanded.cycle[i] * cycle_s);
      left_cmd.value.push_back(commanded.left_m[i] * 1000.0);
      right_cmd.t_s.push_back(commanded.cycle[i] * cycle_s);
      right_cmd.value.push_back(commanded.right_m[i] * 1000.0);
    }
  }
  std::vector<plot::PlotMark> marks = {{o.stand_s, "walk in place"}, {o.stand_s + o.in_place_s, "forward"}};
  if (pushed) marks.push_back({*o.push_at_s, "push"});
  if (r.fell) marks.push_back({r.truth["fall_time_s"].get<double>(), "fell"});
  const std::vector<plot::PlotPanel> panels = {{"torso angle, ground truth (deg)", {roll, pitch}},
                                               {"sole height (mm)", {left, right, left_cmd, right_cmd}}};
  plot::write_png(o.plot_file, plot::draw_time_series(panels, marks));
  std::cout << "plot: " << o.plot_file << "\n";
}

int run_demo_walk(const DemoWalkOptions& o) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM: the services are stopped
  if (o.stand_s + o.in_place_s >= o.seconds && o.speed_mps > 0.0) {
    throw util::InputError("--seconds", "", "must be longer than --stand-s + --in-place-s");
  }
  const std::optional<msg::PushCommand> push = planned_push(o);
  const auto wall_start = std::chrono::steady_clock::now();
  const dds::DdsOptions dds_options = o.dds.resolve();
  const fs::path work = o.work_dir.empty()
                            ? fs::temp_directory_path() / ("naoloop-demo-walk-" + std::to_string(::getpid()))
                            : fs::path(o.work_dir);
  fs::create_directories(work);
  const std::string truth_file = (work / "truth.json").string();
  const std::string stats_file = (work / "loop-stats.json").string();
  const std::string bin = launch::executable_dir();
  std::cout << "naoloop demo-walk: robot '" << o.robot << "' (physics, " << o.clock << ", seed " << o.seed
            << "), " << o.seconds << " s, forward " << o.speed_mps << " m/s; DDS domain "
            << dds_options.domain_id << " (profile " << dds_options.profile << ")\n"
            << std::flush;

  stability_control::RoundTripResult raw;
  if (o.raw_seconds > 0.0) {
    raw = stability_control::measure_raw_round_trip(dds_options, o.raw_seconds, o.rate_hz, stop);
    std::cout << std::fixed << std::setprecision(3) << "  raw DDS round trip: p50 " << raw.latency_ms.p50
              << " ms, p99 " << raw.latency_ms.p99 << " ms\n"
              << std::flush;
  }
  if (stop.requested()) return kInterrupted;

  launch::RunRecording recording("naoloop demo-walk", bin, o.record_file,
                                 launch::ChildDds::from(dds_options));
  dds::DiscoveryMonitor discovery;
  dds::Participant participant(dds_options, "naoloop-demo-walk", &discovery);
  stability_control::PushSender pusher(participant, discovery, o.robot);
  bool push_sent = false;
  CommandedHeights commanded;
  dds::StabilityStateReader state_reader(participant, dds::topics::kStabilityState,
                                         [&](const msg::StabilityState& m, const auto&) {
                                           if (m.robot_id() != o.robot) return;
                                           std::lock_guard<std::mutex> lock(commanded.mutex);
                                           commanded.cycle.push_back(static_cast<double>(m.cycle()));
                                           commanded.left_m.push_back(m.left_foot_height_m());
                                           commanded.right_m.push_back(m.right_foot_height_m());
                                         });
  stability_control::WalkRequestSender requests(participant, o.robot);
  const auto stability = start_stability(o, dds_options, bin, requests, stop);
  if (!stability) return kInterrupted;
  util::ChildProcess sensing(physics_sensing(o, dds_options, truth_file, stats_file).argv(bin), false);
  const LoopEnd end = wait_for_walk(o, sensing, *stability, pusher, push, push_sent, stop);
  if (!end.sensing_status) return end.exit_code;
  stability->stop();
  const bool recorded = recording.stop();
  if (*end.sensing_status != 0) throw std::runtime_error("naoloop-sensing " + sensing.how_it_ended());
  WalkOutcome outcome;
  outcome.truth = launch::read_json_file(truth_file);
  outcome.stats = launch::read_json_file(stats_file);
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  outcome.fell = outcome.truth["fell"].get<bool>();
  outcome.distance_m = outcome.truth.value("distance_m", 0.0);
  print_walk_outcome(outcome);
  if (!o.json_out.empty()) write_walk_json(o, outcome, raw, push, push_sent);
  if (!o.plot_file.empty()) write_walk_plot(o, outcome, commanded, push.has_value());
  if (o.work_dir.empty() && !o.keep) fs::remove_all(work);
  if (push && !push_sent) {
    std::cerr << "naoloop demo-walk: the push was never sent (the robot's push reader was not found)\n";
    return kFailed;
  }
  if (!o.record_file.empty() && !recorded) return kFailed;
  // A run with a push shows what the push did: falling is its result, not the demo's failure.
  return outcome.fell && !push ? kFailed : kOk;
}

}  // namespace

void add_demo_walk_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DemoWalkOptions>();
  auto* cmd = app.add_subcommand(
      "demo-walk", "a physics-simulated NAO stands up, walks in place and forward, driven over DDS");
  cmd->add_option("--seconds", o->seconds, "simulated time of the whole run (default 20)")
      ->check(CLI::Range(1.0, 3600.0));
  cmd->add_option("--speed-mps", o->speed_mps, "forward walking speed (default 0.2)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--stand-s", o->stand_s, "stand this long before walking in place (default 2)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_option("--in-place-s", o->in_place_s, "walk in place this long before walking forward (default 2)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_option("--clock", o->clock, "realtime, or lockstep (faster than real time, reproducible)")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  cmd->add_option("--seed", o->seed, "seed of the simulated robot's sensor noise");
  cmd->add_option("--rate-hz", o->rate_hz, "the robot's cycle (83.3 as LoLA, or 100)")
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--floor-pitch-deg", o->floor_pitch_deg, "an inclined floor (uphill along x)")
      ->check(CLI::Range(-20.0, 20.0));
  cmd->add_option("--controller", o->controller,
                  "the stability service's balance controller (any name `naoloop-stability --help` lists)");
  cmd->add_option("--engine", o->engine,
                  "the stability service's walking engine: walk2014 (default) or preview")
      ->check(CLI::IsMember(walk_engines::walking_engine_names()));
  cmd->add_option("--robot", o->robot, "robot id")->check(util::safe_name_validator());
  cmd->add_option("--raw-seconds", o->raw_seconds, "raw DDS round trip measured first (0: none)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_option("--json", o->json_out, "write the result as JSON to this file");
  cmd->add_option("--record", o->record_file, "record every topic into this MCAP file (naoloop record)");
  cmd->add_option("--plot", o->plot_file, "write torso angle and foot heights against time as PNG");
  auto* push_at = cmd->add_option("--push-at-s", o->push_at_s,
                                  "push the robot at this simulated time (naoloop/push_command)");
  cmd->add_option("--push-impulse-ns", o->push_impulse_ns, "the push's impulse, N s (with --push-at-s)")
      ->needs(push_at);
  cmd->add_option("--push-direction", o->push_direction,
                  "where the push comes from: front (default), back, left, right")
      ->needs(push_at);
  cmd->add_option("--push-duration-s", o->push_duration_s, "how long the push's force lasts (default 0.1)")
      ->needs(push_at);
  push_at->needs(cmd->get_option("--push-impulse-ns"));
  cmd->add_option("--work-dir", o->work_dir, "keep the truth and loop statistics files here");
  cmd->add_flag("--keep", o->keep, "keep the temporary work directory");
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_demo_walk(*o); });
}

}  // namespace naoloop::cli
