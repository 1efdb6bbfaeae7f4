// naoloop topics: lists the topics discovered on the domain, with their types, writers and readers.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/discovery_monitor.h"
#include "platform/dds/participant.h"
#include "platform/util/stop_on_signal.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

struct TopicsOptions {
  dds::DdsFlags dds;
  double wait_s = 2.0;
  bool json = false;
  bool participants = false;
};

int run_topics(const TopicsOptions& options) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM: the table of what was heard so far
  dds::DiscoveryMonitor monitor;
  dds::DdsOptions dds_options = options.dds.resolve();
  dds_options.watch_all = true;  // through a Discovery Server too: every participant, not just matches
  dds::Participant participant(dds_options, "naoloop-topics", &monitor);
  const auto started = std::chrono::steady_clock::now();
  stop.wait_for(std::chrono::milliseconds(static_cast<long>(options.wait_s * 1000)));
  const double listened_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto topics = monitor.topics();
  if (options.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& t : topics) {
      out.push_back({{"topic", t.name},
                     {"type", t.type_name},
                     {"writers", t.writers.size()},
                     {"readers", t.readers.size()},
                     {"writer_participants", t.writer_participants}});
    }
    nlohmann::json doc = {{"topics", out}};
    if (options.participants) {
      nlohmann::json ps = nlohmann::json::array();
      for (const auto& p : monitor.participants())
        ps.push_back({{"name", p.name}, {"guid_prefix", p.guid_prefix}, {"locators", p.locators}});
      doc["participants"] = ps;
    }
    std::cout << doc.dump(2) << "\n";
  } else {
    std::cout << std::left << std::setw(32) << "TOPIC" << std::setw(36) << "TYPE" << std::setw(9) << "WRITERS"
              << std::setw(9) << "READERS"
              << "WRITTEN BY\n";
    for (const auto& t : topics) {
      std::string by;
      for (const auto& name : t.writer_participants) by += (by.empty() ? "" : ", ") + name;
      std::cout << std::left << std::setw(32) << t.name << std::setw(36) << t.type_name << std::setw(9)
                << t.writers.size() << std::setw(9) << t.readers.size() << by << "\n";
    }
    if (options.participants) {
      std::cout << "\nPARTICIPANT                     LOCATORS\n";
      for (const auto& p : monitor.participants()) {
        std::string locs;
        for (const auto& l : p.locators) locs += (locs.empty() ? "" : " ") + l;
        std::cout << std::left << std::setw(32) << p.name << locs << "\n";
      }
    }
    if (topics.empty() && stop.requested()) {
      std::cerr << "naoloop topics: nothing discovered in " << std::fixed << std::setprecision(1)
                << listened_s << " s (interrupted)\n";
    } else if (topics.empty()) {
      std::cerr << "naoloop topics: nothing discovered in " << options.wait_s << " s\n";
    }
  }
  return topics.empty() ? kFailed : kOk;
}

}  // namespace

void add_topics_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<TopicsOptions>();
  auto* cmd = app.add_subcommand("topics", "list discovered topics with their types, writers and readers");
  options->dds.add_to(*cmd);
  cmd->add_option("--wait-s", options->wait_s, "how long to listen to discovery")
      ->check(CLI::Range(0.1, 600.0));
  cmd->add_flag("--json", options->json, "print JSON instead of a table");
  cmd->add_flag("--participants", options->participants, "also list participants and their locators");
  cmd->callback([options, &exit_code] { exit_code = run_topics(*options); });
}

}  // namespace naoloop::cli
