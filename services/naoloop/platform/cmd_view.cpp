// naoloop view: the project's topics live in Foxglove (or Lichtblick) over the Foxglove WebSocket
// protocol (see dds/live_view.h). In Foxglove: "Open connection", Foxglove WebSocket,
// ws://127.0.0.1:8765.
//
// Prints one JSON line on stdout once it listens, {"event":"listening","port":P} (with --port 0 the
// kernel picks the port and P is the real one), and one when it stops, {"event":"stopped", ...}
// with what it served: clients, malformed and refused client messages, messages dropped for slow
// clients, and per topic the samples received and the samples DDS reports lost. Read-only: nothing
// a client sends is published. Stops on Ctrl-C / SIGTERM or after --duration.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/live_view.h"
#include "platform/util/stop_on_signal.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

struct ViewOptions {
  dds::DdsFlags dds;
  std::uint16_t port = 8765;
  std::string bind = "127.0.0.1";
  std::vector<std::string> topics;
  std::size_t max_clients = 8;
  double client_queue_mb = 32;
  bool no_native = false;
  double duration_s = 0;
};

dds::LiveViewOptions live_view_options(const ViewOptions& options) {
  dds::LiveViewOptions view;
  view.server.bind_address = options.bind;
  view.server.port = options.port;
  view.server.max_clients = options.max_clients;
  view.server.queue.max_data_bytes = static_cast<std::size_t>(options.client_queue_mb * 1e6);
  view.topic_globs = options.topics;
  view.native_channels = !options.no_native;
  return view;
}

nlohmann::ordered_json stopped_event(const dds::LiveViewStats& stats) {
  nlohmann::ordered_json topics = nlohmann::ordered_json::object();
  for (const auto& t : stats.topics) {
    if (t.received == 0 && !t.advertised) continue;
    topics[t.topic] = {{"received", t.received}, {"lost", t.lost}};
  }
  const auto& s = stats.server;
  return {{"event", "stopped"},
          {"clients_accepted", s.clients_accepted},
          {"clients_refused", s.clients_refused},
          {"malformed_messages", s.malformed_messages},
          {"refused_requests", s.refused_requests},
          {"dropped_messages", s.dropped_messages},
          {"native_messages", stats.native_messages},
          {"native_samples_dropped", stats.native_samples_dropped},
          {"native_channels", stats.native_channels},
          {"topics", topics}};
}

int run_view(const ViewOptions& options) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM: every connection closed, exit 0
  dds::LiveView view(options.dds.resolve(), live_view_options(options));
  if (options.bind != "127.0.0.1" && options.bind != "::1") {
    std::cerr << "naoloop view: listening on " << options.bind
              << ": whoever reaches this port watches every topic (the server stays read-only)\n";
  }
  std::cout << nlohmann::json{{"event", "listening"}, {"port", view.port()}}.dump() << "\n" << std::flush;
  using Clock = std::chrono::steady_clock;
  const auto deadline = options.duration_s > 0
                            ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(options.duration_s))
                            : Clock::time_point::max();
  while (!stop.wait_for(std::chrono::milliseconds(100)) && Clock::now() < deadline)
    view.advertise_discovered();
  std::cout << stopped_event(view.stats()).dump() << "\n" << std::flush;
  return kOk;
}

}  // namespace

void add_view_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ViewOptions>();
  auto* cmd =
      app.add_subcommand("view", "serve the project's topics live to Foxglove (Foxglove WebSocket protocol)");
  cmd->add_option("--port", options->port, "TCP port to listen on (0: the kernel picks one)")
      ->capture_default_str();
  cmd->add_option("--bind", options->bind, "address to listen on (0.0.0.0 lets other machines watch)")
      ->capture_default_str();
  cmd->add_option("--topics", options->topics,
                  "only topics matching these globs (naoloop/camera_*, joint_state; default: all)");
  cmd->add_option("--max-clients", options->max_clients, "clients served at once; one more is refused")
      ->check(CLI::Range(std::size_t{1}, std::size_t{64}))
      ->capture_default_str();
  cmd->add_option("--client-queue-mb", options->client_queue_mb,
                  "per client, MB of messages waiting to be sent; a slow client loses its oldest")
      ->check(CLI::Range(1.0, 4096.0))
      ->capture_default_str();
  cmd->add_flag("--no-native", options->no_native, "only the topics themselves, no Foxglove-native channels");
  cmd->add_option("--duration", options->duration_s, "stop after this many seconds (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  options->dds.add_to(*cmd);
  cmd->callback([options, &exit_code] { exit_code = run_view(*options); });
}

}  // namespace naoloop::cli
