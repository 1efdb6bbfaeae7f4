// naoloop replay FILE.mcap: republishes a recording on its topics (see dds/raw_replayer.h).
//
// Prints one line on stdout when its writers exist ("replaying N topics from FILE") and a
// summary per topic on stderr at the end. Exit 1 if nothing could be published.
#include <iomanip>
#include <iostream>
#include <memory>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/raw_replayer.h"
#include "platform/recording/mcap_types.h"
#include "platform/util/stop_on_signal.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

struct ReplayCliOptions {
  dds::DdsFlags dds;
  dds::ReplayOptions replay;
};

int run_replay(const ReplayCliOptions& options) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM: the replay stops, its figures print
  std::unique_ptr<dds::Replayer> opened;
  try {
    opened = std::make_unique<dds::Replayer>(options.dds.resolve(), options.replay);
  } catch (const recording::McapError& e) {
    throw std::invalid_argument(e.what());  // not a sound recording: bad input
  }
  dds::Replayer& replayer = *opened;
  for (const auto& s : replayer.skipped()) std::cerr << "naoloop replay: skipping " << s << "\n";
  std::cout << "replaying " << replayer.topics().size() << " topics from " << options.replay.input << "\n"
            << std::flush;
  const dds::ReplayStats stats = replayer.run([&stop] { return stop.requested(); });
  std::cerr << "naoloop replay: " << stats.published << " samples in " << std::fixed << std::setprecision(2)
            << stats.duration_s << " s (" << stats.passes << " passes" << (stats.stopped ? ", stopped" : "")
            << ")\n";
  for (const auto& t : stats.topics) {
    std::cerr << "  " << std::left << std::setw(30) << t.topic << std::right << std::setw(8) << t.published
              << " published, " << t.matched_readers << " readers";
    if (t.failed > 0) std::cerr << ", " << t.failed << " refused";
    std::cerr << "\n";
  }
  if (stats.topics.empty()) {
    std::cerr << "naoloop replay: nothing to replay in " << options.replay.input << "\n";
    return kFailed;
  }
  return stats.failed > 0 ? kFailed : kOk;
}

}  // namespace

void add_replay_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ReplayCliOptions>();
  auto& r = options->replay;
  auto* cmd = app.add_subcommand("replay", "republish an MCAP recording on its topics");
  cmd->add_option("file", r.input, "the MCAP file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--rate", r.rate, "speed factor: 1 recorded pace, 2 twice as fast, 0 as fast as possible")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--topics", r.topics, "only these topics (full or short names, comma separated)")
      ->delimiter(',');
  cmd->add_flag("--loop", r.loop, "start over at the end until Ctrl-C");
  cmd->add_option("--wait-s", r.wait_for_readers_s, "wait this long at most for readers before publishing")
      ->check(CLI::NonNegativeNumber);
  options->dds.add_to(*cmd);
  cmd->callback([options, &exit_code] { exit_code = run_replay(*options); });
}

}  // namespace naoloop::cli
