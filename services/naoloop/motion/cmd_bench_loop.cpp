// naoloop bench-loop: the motion loop's timing over DDS, against a raw Fast DDS round trip of the same
// payload measured in the same run.
//
// 1. raw: this process publishes JointState, `naoloop raw-echo` (another process) answers each with a
//    JointCommand at once (no physics, no walking): the floor the loop cannot beat.
// 2. loop: naoloop-sensing (physics, real time) and naoloop-stability (walking in place) as separate
//    processes; the sensing service measures command received minus sensor stamp, missed cycles and
//    the jitter of its cycle start (--loop-stats-out).
// Prints median, p99 and max of both, their ratios, missed cycles and jitter; --json writes them.
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "command.h"
#include "motion/stability_control/motion_loop_run.h"
#include "motion_commands.h"
#include "platform/dds/cli_options.h"
#include "platform/launch/executable_dir.h"
#include "platform/launch/run_report.h"
#include "platform/launch/service_launch.h"
#include "platform/util/child_process.h"
#include "platform/util/realtime_priority.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::cli {
namespace {

namespace fs = std::filesystem;

struct BenchLoopOptions {
  dds::DdsFlags dds;
  double seconds = 120.0;
  bool quick = false;
  double rate_hz = 1.0 / 0.012;
  double raw_seconds = 0.0;  // 0: a quarter of the loop's time, 3 s to 30 s
  std::string controller = "torso_p";
  std::string json_out;
  int rt_priority = 0;  // SCHED_FIFO for every process of both measurements (0: normal scheduling)
};

struct EchoOptions {
  dds::DdsFlags dds;
  std::string robot;
  int rt_priority = 0;
};

double ratio(double loop, double raw) { return raw > 0.0 ? loop / raw : 0.0; }

// What the sensing service measured of the loop (--loop-stats-out) and the test rig's truth.
struct LoopRun {
  nlohmann::json stats;
  nlohmann::json truth;
};

// The loop: naoloop-stability walking in place, then naoloop-sensing (physics, real time) for
// --seconds, both with --rt-priority. Nothing once `stop` is requested (both services stopped).
std::optional<LoopRun> run_loop(const BenchLoopOptions& o, const dds::DdsOptions& dds_options,
                                const util::StopSignal& stop) {
  const fs::path work = fs::temp_directory_path() / ("naoloop-bench-loop-" + std::to_string(::getpid()));
  fs::create_directories(work);
  const std::string stats_file = (work / "loop-stats.json").string();
  const std::string truth_file = (work / "truth.json").string();
  const std::string robot = "bench-1";
  const std::string bin = launch::executable_dir();
  dds::Participant participant(dds_options, "naoloop-bench-loop");
  stability_control::WalkRequestSender requests(participant, robot);
  requests.send(1, 0, msg::MOTION_WALK, 0.0);  // walking in place: the engine's full cycle
  launch::StabilityLaunch stability_launch;
  stability_launch.robot = robot;
  stability_launch.controller = o.controller;
  stability_launch.rate_hz = o.rate_hz;
  stability_launch.rt_priority = o.rt_priority;
  stability_launch.dds = launch::ChildDds::from(dds_options);
  util::ChildProcess stability(stability_launch.argv(bin), false);
  auto stability_alive = [&stability] {
    if (!stability.running()) throw std::runtime_error("naoloop-stability " + stability.how_it_ended());
  };
  if (!requests.wait_delivered(30.0, stop, stability_alive)) {
    if (stop.requested()) return std::nullopt;
    throw std::runtime_error("naoloop-stability never received the walk request");
  }
  launch::SensingLaunch sensing_launch;
  sensing_launch.robot = robot;
  sensing_launch.backend = "physics";
  sensing_launch.clock = "realtime";
  sensing_launch.rate_hz = o.rate_hz;
  sensing_launch.duration_s = o.seconds;
  sensing_launch.loop_stats_out = stats_file;
  sensing_launch.truth_out = truth_file;
  sensing_launch.rt_priority = o.rt_priority;
  sensing_launch.dds = launch::ChildDds::from(dds_options);
  util::ChildProcess sensing(sensing_launch.argv(bin), false);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds + 60.0);
  std::optional<int> status;
  while (!(status = sensing.wait(std::chrono::milliseconds(200))) && !stop.requested() &&
         std::chrono::steady_clock::now() < deadline) {
  }
  if (!status && stop.requested()) {
    sensing.stop(SIGINT);
    stability.stop();
    fs::remove_all(work);
    return std::nullopt;
  }
  if (!status) {
    sensing.stop();
    stability.stop();
    throw std::runtime_error("naoloop-sensing did not finish its " + std::to_string(o.seconds) + " s");
  }
  stability.stop();
  if (*status != 0) throw std::runtime_error("naoloop-sensing " + sensing.how_it_ended());
  LoopRun run{launch::read_json_file(stats_file), launch::read_json_file(truth_file)};
  fs::remove_all(work);
  return run;
}

// The raw round trip against the loop: p50, p99, max, their ratios, missed cycles, jitter, load.
void print_loop_table(const stability_control::RoundTripResult& raw, const LoopRun& loop,
                      const nlohmann::ordered_json& load_before, const nlohmann::ordered_json& load_after) {
  const auto& stats = loop.stats;
  const auto& truth = loop.truth;
  const auto& latency = stats["latency_ms"];
  const auto& jitter = stats["jitter_ms"];
  const double cycle_ms = stats["cycle_s"].get<double>() * 1000.0;
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "                      p50 ms    p99 ms    max ms\n";
  std::cout << "raw DDS round trip  " << std::setw(8) << raw.latency_ms.p50 << "  " << std::setw(8)
            << raw.latency_ms.p99 << "  " << std::setw(8) << raw.latency_ms.max << "   (" << raw.answered
            << " of " << raw.sent << " answered)\n";
  std::cout << "motion loop         " << std::setw(8) << latency["p50"].get<double>() << "  " << std::setw(8)
            << latency["p99"].get<double>() << "  " << std::setw(8) << latency["max"].get<double>() << "   ("
            << stats["commands"].get<std::uint64_t>() << " commands)\n";
  std::cout << std::setprecision(2) << "loop / raw          " << std::setw(8)
            << ratio(latency["p50"].get<double>(), raw.latency_ms.p50) << "  " << std::setw(8)
            << ratio(latency["p99"].get<double>(), raw.latency_ms.p99) << "  " << std::setw(8)
            << ratio(latency["max"].get<double>(), raw.latency_ms.max) << "\n";
  std::cout << std::setprecision(3) << "cycle " << cycle_ms << " ms: p99 latency is "
            << latency["p99"].get<double>() / cycle_ms * 100.0 << " % of a cycle; missed cycles "
            << stats["missed_cycles"].get<std::uint64_t>() << " of " << stats["cycles"].get<std::uint64_t>()
            << "; cycle start jitter p50 " << jitter["p50"].get<double>() << " ms, p99 "
            << jitter["p99"].get<double>() << " ms, max " << jitter["max"].get<double>() << " ms; overruns "
            << stats["overruns"].get<std::uint64_t>() << "\n";
  std::cout << std::setprecision(2) << "machine load " << load_before["load_1min"].get<double>()
            << " before, " << load_after["load_1min"].get<double>() << " after (1 min average, "
            << load_after["cores"].get<unsigned>() << " cores); robot "
            << (truth["fell"].get<bool>() ? "fell" : "stood") << "\n";
}

void write_loop_json(const BenchLoopOptions& o, const stability_control::RoundTripResult& raw,
                     const LoopRun& loop, const nlohmann::ordered_json& load_before,
                     const nlohmann::ordered_json& load_after) {
  const auto& stats = loop.stats;
  const auto& latency = stats["latency_ms"];
  nlohmann::ordered_json doc = {{"seconds", o.seconds},
                                {"rate_hz", o.rate_hz},
                                {"controller", o.controller},
                                {"rt_priority", o.rt_priority},
                                {"raw_dds_round_trip_ms", launch::to_json(raw.latency_ms)},
                                {"raw_sent", raw.sent},
                                {"raw_answered", raw.answered},
                                {"loop_latency_ms", stats["latency_ms"]},
                                {"ratio_loop_to_raw",
                                 {{"p50", ratio(latency["p50"].get<double>(), raw.latency_ms.p50)},
                                  {"p99", ratio(latency["p99"].get<double>(), raw.latency_ms.p99)},
                                  {"max", ratio(latency["max"].get<double>(), raw.latency_ms.max)}}},
                                {"missed_cycles", stats["missed_cycles"]},
                                {"cycles", stats["cycles"]},
                                {"overruns", stats["overruns"]},
                                {"jitter_ms", stats["jitter_ms"]},
                                {"fell", loop.truth["fell"]},
                                {"load_before", load_before},
                                {"load_after", load_after}};
  std::ofstream(o.json_out) << doc.dump(2) << "\n";
}

int run_bench_loop(BenchLoopOptions& o) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  if (o.quick) o.seconds = 10.0;
  const double raw_s = o.raw_seconds > 0.0 ? o.raw_seconds : std::clamp(o.seconds / 4.0, 3.0, 30.0);
  const dds::DdsOptions dds_options = o.dds.resolve();
  const auto load_before = launch::machine_load();
  // This process (the raw round trip's publisher) first; the children inherit the policy across fork
  // and are given the flag as well.
  if (const std::string why = util::set_realtime_priority(o.rt_priority); !why.empty()) {
    throw std::runtime_error(why);
  }
  std::cout << "naoloop bench-loop: raw round trip for " << raw_s << " s, then the loop for " << o.seconds
            << " s at " << o.rate_hz << " Hz (DDS domain " << dds_options.domain_id << ", profile "
            << dds_options.profile << ")\n"
            << std::flush;
  const stability_control::RoundTripResult raw =
      stability_control::measure_raw_round_trip(dds_options, raw_s, o.rate_hz, stop, o.rt_priority);
  if (stop.requested()) return kInterrupted;
  std::cout << std::fixed << std::setprecision(3) << "raw round trip: p50 " << raw.latency_ms.p50
            << " ms, p99 " << raw.latency_ms.p99 << " ms, max " << raw.latency_ms.max << " ms ("
            << raw.answered << " of " << raw.sent << " answered)\n"
            << std::flush;

  const std::optional<LoopRun> run = run_loop(o, dds_options, stop);
  if (!run) return kInterrupted;
  const LoopRun& loop = *run;
  const auto load_after = launch::machine_load();

  print_loop_table(raw, loop, load_before, load_after);
  if (!o.json_out.empty()) write_loop_json(o, raw, loop, load_before, load_after);
  return kOk;
}

}  // namespace

void add_bench_loop_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchLoopOptions>();
  auto* cmd = app.add_subcommand("bench-loop",
                                 "motion loop latency over DDS (physics sensing + stability service) against "
                                 "a raw Fast DDS round trip of the same payload");
  cmd->add_option("--seconds", o->seconds, "how long the loop runs (default 120)")
      ->check(CLI::Range(1.0, 3600.0));
  cmd->add_flag("--quick", o->quick, "about 10 s in all (CI)");
  cmd->add_option("--rate-hz", o->rate_hz, "the robot's cycle (83.3 as LoLA, or 100)")
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--raw-seconds", o->raw_seconds, "how long the raw round trip runs (default: a quarter)")
      ->check(CLI::Range(1.0, 600.0));
  cmd->add_option("--controller", o->controller, "the stability service's balance controller");
  cmd->add_option("--json", o->json_out, "write the figures as JSON to this file");
  cmd->add_option(
         "--rt-priority", o->rt_priority,
         "run every process under SCHED_FIFO at this priority (1..99; needs CAP_SYS_NICE; 0: normal)")
      ->check(CLI::Range(0, 99));
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_bench_loop(*o); });
}

void add_raw_echo_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EchoOptions>();
  auto* cmd =
      app.add_subcommand("raw-echo", "bench-loop's echo process: answers JointState with JointCommand");
  cmd->group("");  // internal: started by bench-loop and demo-walk
  cmd->add_option("--robot", o->robot, "robot id to answer")->required();
  cmd->add_option("--rt-priority", o->rt_priority, "SCHED_FIFO priority (0: normal)")
      ->check(CLI::Range(0, 99));
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] {
    util::StopSignal stop;
    const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM (from bench-loop): the echo ends
    if (const std::string why = util::set_realtime_priority(o->rt_priority); !why.empty()) {
      std::cerr << "naoloop raw-echo: " << why << "\n";
    }
    stability_control::run_raw_echo(o->dds.resolve(), o->robot, stop);
    exit_code = kOk;
  });
}

}  // namespace naoloop::cli
