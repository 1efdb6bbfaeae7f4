// naoloop echo TOPIC: prints the samples of a topic as JSON lines.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/json_codec.h"
#include "platform/dds/participant.h"
#include "platform/util/stop_on_signal.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

struct EchoOptions {
  dds::DdsFlags dds;
  std::string topic;
  long count = 0;          // 0: until interrupted
  double timeout_s = 0.0;  // 0: no limit
  std::string robot;       // only this robot's samples
  bool with_data = false;
};

int run_echo(const EchoOptions& options) {
  const dds::TopicSpec* spec = dds::find_topic(options.topic);
  if (spec == nullptr) {
    std::string names;
    for (const auto& t : dds::topics::kAll) names += "\n  " + std::string(t.name);
    throw std::invalid_argument("unknown topic '" + options.topic + "'; the project's topics are:" + names);
  }
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM end the echo (exit 0)
  std::mutex mutex;
  std::condition_variable done;
  long printed = 0;
  dds::Participant participant(options.dds.resolve(), "naoloop-echo");
  auto reader = dds::make_json_reader(
      participant, *spec,
      [&](const nlohmann::ordered_json& sample) {
        std::lock_guard<std::mutex> lock(mutex);
        if (options.count > 0 && printed >= options.count) return;
        if (!options.robot.empty() && sample.value("robot_id", "") != options.robot) return;
        std::cout << sample.dump() << "\n" << std::flush;
        if (++printed == options.count) done.notify_all();
      },
      options.with_data);
  using Clock = std::chrono::steady_clock;
  const auto deadline = options.timeout_s > 0
                            ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(options.timeout_s))
                            : Clock::time_point::max();
  std::unique_lock<std::mutex> lock(mutex);
  while (!stop.requested() && Clock::now() < deadline && (options.count == 0 || printed < options.count)) {
    done.wait_for(lock, std::chrono::milliseconds(20));
  }
  reader.reset();
  if (stop.requested()) return kOk;
  if (options.count > 0 && printed < options.count) {
    std::cerr << "naoloop echo: " << printed << " of " << options.count << " samples in " << options.timeout_s
              << " s\n";
    return kFailed;
  }
  return kOk;
}

}  // namespace

void add_echo_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EchoOptions>();
  auto* cmd = app.add_subcommand("echo", "print the samples of a topic as JSON lines");
  cmd->add_option("topic", options->topic, "topic name, e.g. naoloop/joint_state or joint_state")->required();
  cmd->add_option("--count,-n", options->count, "stop after N samples (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--timeout-s", options->timeout_s,
                  "give up after this many seconds (exit 1 if short of --count)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--robot", options->robot, "only samples of this robot id");
  cmd->add_flag("--with-data", options->with_data, "include image bytes");
  options->dds.add_to(*cmd);
  cmd->callback([options, &exit_code] { exit_code = run_echo(*options); });
}

}  // namespace naoloop::cli
