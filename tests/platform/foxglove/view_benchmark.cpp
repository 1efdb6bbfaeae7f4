// The live view's targets, measured against a `naoloop view` child process on loopback:
//
//   view_benchmark [--quick] [--skip-demo] [--seconds S] [--domain 224]
//
// 0. (not with --quick) a running demo: `naoloop demo --record` beside the view; every topic of
//    the recording (every topic the demo published) must have been a channel of the view;
// 1. joint states at 83.3 Hz to one client: the latency the view adds (a message's arrival at
//    the client minus the view's DDS reception of its sample), p50 / p99 / max; target p99 <= 5 ms;
// 2. four clients on both cameras (640x480 YUYV, 30 Hz each) and the joint states: the DDS samples
//    the robot side published against those the view received (target: none lost), and what each
//    client received and the view dropped for it; 2b. the same with the native images (converted by
//    the view to foxglove.RawImage JSON, base64) instead of the topic;
// 3. one reading client's joint-state latency beside a client that subscribes to both cameras and
//    never reads, against the same client alone, in alternating windows of one run (target: not
//    raised; ratio printed).
// Every figure is printed; only a failure to run (the view not starting, a client not connecting)
// exits non-zero. --quick (what ctest runs) takes a few seconds per part.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench_ws_client.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/recording/mcap_reader.h"
#include "platform/util/child_process.h"
#include "support/process_helpers.h"
#include "view_samples.h"

namespace naoloop::bench {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

const std::string kNaoloop = std::string(NAOLOOP_BIN_DIR) + "/naoloop";

// The robot side: joint states at 83.3 Hz and, if asked, both cameras at 30 Hz, stamped now.
class RobotPublisher {
 public:
  RobotPublisher(int domain, bool cameras)
      : participant_(options(domain), "view-benchmark-robot"),
        joints_(participant_, dds::topics::kJointState),
        images_(participant_, dds::topics::kCameraImage),
        cameras_(cameras) {}

  // Waits (bounded) until the view's readers match this side's writers both ways, so that every
  // sample published after it counts.
  void wait_matched() {
    for (int i = 0; i < 500 && (joints_.matched_readers() == 0 || images_.matched_readers() == 0); ++i) {
      std::this_thread::sleep_for(20ms);
    }
    std::this_thread::sleep_for(300ms);  // the readers' side of the match
  }

  void run_for(std::chrono::milliseconds duration) {
    msg::CameraImage image = test::view_camera_image(0, 640, 480);
    const auto start = std::chrono::steady_clock::now();
    const auto end = start + duration;
    auto next_joint = start, next_image = start;
    int i = 0;
    while (std::chrono::steady_clock::now() < end) {
      const auto next = cameras_ ? std::min(next_joint, next_image) : next_joint;
      std::this_thread::sleep_until(next);
      if (std::chrono::steady_clock::now() >= next_joint) {
        msg::JointState joints = test::view_joint_state(i++);
        joints.stamp_ns(realtime_ns());
        joints_.write(joints);
        ++joints_sent_;
        next_joint += 12ms;
      }
      if (cameras_ && std::chrono::steady_clock::now() >= next_image) {
        for (const auto camera : {msg::CAMERA_TOP, msg::CAMERA_BOTTOM}) {
          image.camera(camera);
          image.stamp_ns(realtime_ns());
          image.sequence_number(image.sequence_number() + 1);
          images_.write(image);
          ++images_sent_;
        }
        next_image += std::chrono::microseconds(33333);
      }
    }
  }
  int joints_sent() const { return joints_sent_; }
  int images_sent() const { return images_sent_; }

 private:
  static dds::DdsOptions options(int domain) {
    dds::DdsOptions o;
    o.domain_id = domain;
    o.profile = "loopback";
    return o;
  }
  dds::Participant participant_;
  dds::JointStateWriter joints_;
  dds::CameraImageWriter images_;
  bool cameras_;
  int joints_sent_ = 0, images_sent_ = 0;
};

// `naoloop view --port 0` on the domain; stop() returns its "stopped" line.
class View {
 public:
  explicit View(int domain)
      : process_(
            {kNaoloop, "view", "--port", "0", "--domain", std::to_string(domain), "--max-clients", "8"}) {
    const json listening = json::parse(process_.read_line(20s).value_or("{}"), nullptr, false);
    if (listening.is_discarded() || !listening.contains("port"))
      throw std::runtime_error("naoloop view did not start");
    port_ = listening["port"];
  }
  std::uint16_t port() const { return port_; }
  json stop() {
    process_.stop(SIGINT, 10s);
    const json stopped = json::parse(process_.read_line(5s).value_or("{}"), nullptr, false);
    return stopped.is_discarded() ? json::object() : stopped;
  }

 private:
  util::ChildProcess process_;
  std::uint16_t port_ = 0;
};

struct Percentiles {
  double p50_ms = 0, p99_ms = 0, max_ms = 0;
  std::size_t count = 0;
};

Percentiles percentiles(std::vector<std::int64_t> ns) {
  Percentiles p;
  p.count = ns.size();
  if (ns.empty()) return p;
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns[std::min(ns.size() - 1, static_cast<std::size_t>(q * ns.size()))] / 1e6;
  };
  p.p50_ms = at(0.50);
  p.p99_ms = at(0.99);
  p.max_ms = ns.back() / 1e6;
  return p;
}

void wait_subscribed(const std::vector<std::unique_ptr<BenchClient>>& clients, std::size_t each) {
  for (int i = 0; i < 500; ++i) {
    bool all = true;
    for (const auto& c : clients) all = all && c->subscribed() >= each;
    if (all) return;
    std::this_thread::sleep_for(20ms);
  }
  throw std::runtime_error("a client did not get its channels advertised");
}

// Part 1: one reading client on the joint states, nothing else published.
Percentiles joint_latency(int domain, std::chrono::milliseconds duration) {
  View view(domain);
  RobotPublisher robot(domain, false);
  robot.wait_matched();
  std::thread warm([&] { robot.run_for(500ms); });  // the topics appear, the client subscribes
  std::vector<std::unique_ptr<BenchClient>> clients;
  clients.push_back(std::make_unique<BenchClient>(view.port(), std::set<std::string>{"naoloop/joint_state"}));
  wait_subscribed(clients, 1);
  warm.join();
  const std::size_t before = clients[0]->latencies_ns("naoloop/joint_state").size();
  robot.run_for(duration);
  std::this_thread::sleep_for(200ms);
  auto latencies = clients[0]->latencies_ns("naoloop/joint_state");
  latencies.erase(latencies.begin(), latencies.begin() + static_cast<std::ptrdiff_t>(before));
  view.stop();
  return percentiles(latencies);
}

struct SlowClientEffect {
  Percentiles alone, beside;
  std::string dropped;
};

// Part 3: one view, both cameras published, one client reading the joint states throughout; in
// alternating windows (alone, beside, alone, beside) a second client subscribes to both cameras
// and never reads, and is gone again in the next window. Alternating keeps the machine's load,
// which drifts, out of the comparison.
SlowClientEffect slow_client_effect(int domain, std::chrono::milliseconds duration) {
  constexpr int kRounds = 2;
  View view(domain);
  RobotPublisher robot(domain, true);
  robot.wait_matched();
  std::thread warm([&] { robot.run_for(500ms); });
  std::vector<std::unique_ptr<BenchClient>> reader;
  reader.push_back(std::make_unique<BenchClient>(view.port(), std::set<std::string>{"naoloop/joint_state"}));
  wait_subscribed(reader, 1);
  warm.join();
  std::vector<std::int64_t> alone, beside;
  for (int round = 0; round < kRounds; ++round) {
    for (const bool stalled : {false, true}) {
      std::vector<std::unique_ptr<BenchClient>> slow;
      if (stalled) {
        slow.push_back(
            std::make_unique<BenchClient>(view.port(), std::set<std::string>{"naoloop/camera_image"}, false));
        wait_subscribed(slow, 1);
      }
      const std::size_t before = reader[0]->latencies_ns("naoloop/joint_state").size();
      robot.run_for(duration / kRounds);
      const auto all = reader[0]->latencies_ns("naoloop/joint_state");
      (stalled ? beside : alone)
          .insert((stalled ? beside : alone).end(), all.begin() + static_cast<std::ptrdiff_t>(before),
                  all.end());
    }
  }
  const json stopped = view.stop();
  return {percentiles(alone), percentiles(beside), stopped.value("dropped_messages", json(0)).dump()};
}

// Part 2 (`native` false: the topics themselves) and 2b (`native`: the Foxglove-native images,
// converted by the view, base64 in JSON).
bool four_clients_on_both_cameras(int domain, std::chrono::milliseconds duration, bool native) {
  const std::set<std::string> topics =
      native ? std::set<std::string>{"foxglove/camera/nao-3/top/image", "foxglove/camera/nao-3/bottom/image",
                                     "naoloop/joint_state"}
             : std::set<std::string>{"naoloop/camera_image", "naoloop/joint_state"};
  View view(domain);
  RobotPublisher robot(domain, true);
  robot.wait_matched();
  std::thread warm([&] { robot.run_for(500ms); });
  std::vector<std::unique_ptr<BenchClient>> clients;
  for (int i = 0; i < 4; ++i) {
    clients.push_back(std::make_unique<BenchClient>(view.port(), topics));
  }
  wait_subscribed(clients, topics.size());
  warm.join();
  const auto image_latencies = [&](const BenchClient& client) {
    std::vector<std::int64_t> all;
    for (const auto& topic : topics) {
      if (topic == "naoloop/joint_state") continue;
      const auto some = client.latencies_ns(topic);
      all.insert(all.end(), some.begin(), some.end());
    }
    return all;
  };
  std::vector<std::size_t> before;
  for (const auto& c : clients) before.push_back(image_latencies(*c).size());
  const int images_before = robot.images_sent();
  robot.run_for(duration);
  std::this_thread::sleep_for(300ms);
  const json stopped = view.stop();
  const json& served = stopped["topics"];
  const std::uint64_t images_received = served["naoloop/camera_image"].value("received", 0ull);
  const std::uint64_t joints_received = served["naoloop/joint_state"].value("received", 0ull);
  const std::uint64_t reader_lost =
      served["naoloop/camera_image"].value("lost", 0ull) + served["naoloop/joint_state"].value("lost", 0ull);
  const std::uint64_t images_lost =
      robot.images_sent() - std::min<std::uint64_t>(robot.images_sent(), images_received);
  const std::uint64_t joints_lost =
      robot.joints_sent() - std::min<std::uint64_t>(robot.joints_sent(), joints_received);
  std::printf(
      "%s four clients on both cameras (640x480 YUYV, 2 x 30 Hz)%s and joint states (83.3 Hz), %.1f s:\n",
      native ? "2b." : "2.", native ? " as native images (foxglove.RawImage, base64 JSON)" : "",
      duration.count() / 1000.0);
  std::printf(
      "  robot side: %d images and %d joint states published; the view received %llu and %llu: "
      "DDS samples lost: %llu (target 0; the view's readers report %llu lost)\n",
      robot.images_sent(), robot.joints_sent(), static_cast<unsigned long long>(images_received),
      static_cast<unsigned long long>(joints_received),
      static_cast<unsigned long long>(images_lost + joints_lost),
      static_cast<unsigned long long>(reader_lost));
  for (std::size_t i = 0; i < clients.size(); ++i) {
    const auto images = image_latencies(*clients[i]);
    const Percentiles p =
        percentiles({images.begin() + static_cast<std::ptrdiff_t>(before[i]), images.end()});
    std::printf(
        "  client %zu: %zu images in the measured part (%d published), image latency p50 %.2f ms, "
        "p99 %.2f ms\n",
        i + 1, p.count, robot.images_sent() - images_before, p.p50_ms, p.p99_ms);
  }
  std::printf("  messages the view dropped for slow clients: %s; samples its conversion dropped: %s\n",
              stopped.value("dropped_messages", json(0)).dump().c_str(),
              stopped.value("native_samples_dropped", json(0)).dump().c_str());
  return true;
}

// Part 0: the topics of a whole demo, as the recorder saw them, against the view's channels.
bool demo_topics_visible(int domain) {
  View view(domain);
  BenchClient client(view.port(), {});
  const auto dir = test::fresh_dir("view-benchmark-demo");
  const std::string file = (dir / "demo.mcap").string();
  const auto result = test::run_command({kNaoloop, "demo", "--domain", std::to_string(domain), "--record",
                                         file, "--work-dir", (dir / "work").string()},
                                        600s, test::Stderr::kDiscarded);
  std::this_thread::sleep_for(500ms);
  const std::set<std::string> channels = client.advertised();
  view.stop();
  std::set<std::string> recorded;
  const recording::McapReader reader(file);
  for (const auto& [id, channel] : reader.channels()) recorded.insert(channel.topic);
  std::string missing, native;
  std::size_t seen = 0;
  for (const auto& topic : recorded) {
    if (channels.count(topic) != 0)
      ++seen;
    else
      missing += " " + topic;
  }
  for (const auto& topic : channels) {
    if (topic.rfind("foxglove/", 0) == 0) native += " " + topic;
  }
  std::printf(
      "0. a running demo (naoloop demo, exit %d): %zu of the %zu topics it published were channels of the "
      "view (target: all)%s%s\n  native channels:%s\n",
      result.status, seen, recorded.size(), missing.empty() ? "" : "; missing:", missing.c_str(),
      native.c_str());
  std::filesystem::remove_all(dir);
  return seen == recorded.size();
}

int run(bool quick, bool with_demo, double seconds, int domain) {
  const auto duration = std::chrono::milliseconds(static_cast<int>((quick ? 1.0 : seconds) * 1000));
  std::printf("view_benchmark: naoloop view on loopback, domain %d, %s\n", domain, quick ? "quick" : "full");
  if (with_demo) demo_topics_visible(domain);
  const Percentiles alone = joint_latency(domain, duration);
  std::printf(
      "1. joint states at 83.3 Hz, one client: added latency p50 %.3f ms, p99 %.3f ms, max %.3f ms "
      "(%zu samples; target p99 <= 5 ms)\n",
      alone.p50_ms, alone.p99_ms, alone.max_ms, alone.count);
  four_clients_on_both_cameras(domain, duration, false);
  four_clients_on_both_cameras(domain, duration, true);
  std::printf("3. a client that never reads, subscribed to both cameras, beside a reading client:\n");
  const SlowClientEffect effect = slow_client_effect(domain, duration);
  const Percentiles& without = effect.alone;
  const Percentiles& beside = effect.beside;
  std::printf("  the client that never reads: %s messages dropped for it by the view\n",
              effect.dropped.c_str());
  std::printf(
      "  the reading client's joint-state latency with the cameras published, alone: p50 %.3f ms, p99 %.3f "
      "ms, "
      "max %.3f ms (%zu samples)\n",
      without.p50_ms, without.p99_ms, without.max_ms, without.count);
  std::printf(
      "  beside the client that never reads: p50 %.3f ms, p99 %.3f ms, max %.3f ms (%zu samples): "
      "p99 ratio %.2fx, p50 ratio %.2fx (target: not raised)\n",
      beside.p50_ms, beside.p99_ms, beside.max_ms, beside.count,
      without.p99_ms > 0 ? beside.p99_ms / without.p99_ms : 0.0,
      without.p50_ms > 0 ? beside.p50_ms / without.p50_ms : 0.0);
  return alone.count > 0 && without.count > 0 && beside.count > 0 ? 0 : 1;
}

}  // namespace
}  // namespace naoloop::bench

int main(int argc, char** argv) {
  CLI::App app("naoloop view's latency, load and slow-client targets");
  bool quick = false, skip_demo = false;
  double seconds = 10;
  int domain = 224;
  app.add_flag("--quick", quick, "a few seconds per part (ctest)");
  app.add_flag("--skip-demo", skip_demo,
               "leave out part 0 (a whole naoloop demo; --quick leaves it out too)");
  app.add_option("--seconds", seconds, "seconds measured per part")->check(CLI::Range(0.5, 600.0));
  app.add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  CLI11_PARSE(app, argc, argv);
  try {
    return naoloop::bench::run(quick, !quick && !skip_demo, seconds, domain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "view_benchmark: %s\n", e.what());
    return 1;
  }
}
