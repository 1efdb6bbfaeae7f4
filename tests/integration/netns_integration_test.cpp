// Across hosts: the robot (naoloop-sensing with the sim backend and naoloop-marker-detection) and
// the station (naoloop-calibration-solver and `naoloop calibrate`) run in two network namespaces
// joined by a veth pair, with the LAN profile, and calibrate across that link.
//   MulticastDiscovery  the LAN profile as it is: SIMPLE discovery over multicast on the veth.
//   DiscoveryServer     the same transports, discovery through a Fast DDS Discovery Server in the
//                       station's namespace, on a link without multicast flags or route. The
//                       station names the server with --discovery-server, the robot with the
//                       environment; every participant is a discovery client, and clients take no
//                       part in multicast discovery, so the station discovers the robot only
//                       through the server (a robot left on SIMPLE stays unseen).
// What crossed the link is checked from the station's side (`naoloop topics --participants` in
// its namespace): the robot's participants carry another host id than the station's and are
// reached over UDPv4 on the robot's veth address only (no SHM, nothing on 127.x), although both
// namespaces see the same /dev/shm; the station's own participants meet over SHM; and the
// station's veth received the traffic. The hidden truth (--truth-out) is read only after the
// calibration, for the check. Needs root (network namespaces); skipped otherwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "calibration/core/ground_projection.h"
#include "calibration/core/settings.h"
#include "calibration/rig/template_robot.h"
#include "integration/netns.h"
#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using netns::NetnsPair;

const std::string kBin = NAOLOOP_BIN_DIR;
const std::string kSource = NAOLOOP_SOURCE_DIR;
const std::string kRobot = "nao-netns";

struct Variant {
  int subnet;  // 10.77.<subnet>.0/24
  int domain;
  bool discovery_server;  // else multicast discovery
  std::uint64_t seed;     // the simulated robot (2: the robot of station_integration_test.cpp)
};

// Prints the processes' output once at the end of a test that failed.
struct PrintOnFailure {
  const std::string& log;
  ~PrintOnFailure() {
    if (::testing::Test::HasFailure()) std::cout << "---- output ----\n" << log;
  }
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "01.0f.a3.5c...." -> the two bytes after the vendor id: Fast DDS's host id.
std::string host_id_of_guid(const std::string& prefix) { return prefix.substr(3, 5); }

// The discovered participants and their locators, as the station sees them.
struct Participants {
  nlohmann::json robot = nlohmann::json::array();    // sensing/..., marker_detection/...
  nlohmann::json station = nlohmann::json::array();  // calibration_solver/..., naoloop-calibrate
  bool discovery_server = false;                     // the server with id 0 (fastdds discovery -i 0)
};

Participants discovered_from_station(const NetnsPair& net, const std::vector<std::string>& dds,
                                     std::string& log) {
  std::vector<std::string> argv = {kBin + "/naoloop", "topics", "--json", "--participants", "--wait-s", "4"};
  argv.insert(argv.end(), dds.begin(), dds.end());
  const auto result = netns::run_command(net.in_station(argv), 30000ms);
  log +=
      "naoloop topics (station namespace), status " + std::to_string(result.status) + ":\n" + result.output;
  Participants out;
  const auto start = result.output.find('{');
  if (start == std::string::npos) return out;
  const auto doc = nlohmann::json::parse(result.output.substr(start), nullptr, false);
  if (!doc.is_object() || !doc.contains("participants")) return out;
  for (const auto& p : doc["participants"]) {
    const std::string name = p["name"];
    if (name.rfind("sensing/", 0) == 0 || name.rfind("marker_detection", 0) == 0) out.robot.push_back(p);
    if (name.rfind("calibration_solver/", 0) == 0 || name == "naoloop-calibrate") out.station.push_back(p);
    if (p["guid_prefix"].get<std::string>().rfind("44.53.00.5f", 0) == 0) out.discovery_server = true;
    std::cout << "[ across hosts ] the station sees " << name << " at " << p["locators"].dump() << "\n";
  }
  return out;
}

void run_across_hosts(const Variant& v) {
  const auto start = std::chrono::steady_clock::now();
  netns::remove_stale_namespaces();
  std::optional<NetnsPair> net;
  try {
    net.emplace(v.subnet, !v.discovery_server);
  } catch (const netns::NetnsUnavailable& e) {
    GTEST_SKIP() << "no network namespaces here: " << e.what();
  }
  const fs::path dir = fs::temp_directory_path() /
                       ("naoloop-netns-it-" + std::to_string(::getpid()) + "-" + std::to_string(v.domain));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string truth_file = (dir / "truth.yaml").string();
  const std::string json_path = (dir / "calibrate.json").string();
  // The dense set (18 poses), as `naoloop demo` and so station_integration_test.cpp: with the
  // planned 6 poses (poses.yaml) one standard deviation of the top camera's ground projection at
  // 3 m is 24.5 mm, too close to the 40 mm bound for a test that has to pass every run.
  const std::string pose_file = kSource + "/config/calibration/poses_dense.yaml";
  const std::string server = net->station_ip() + ":11811";
  std::string log = "work directory (kept when the test fails): " + dir.string() + "\n";
  const PrintOnFailure print_log{log};

  // Robot and station both take the LAN profile; the Discovery Server variant also names the
  // server: the station on its command line, the robot through the environment.
  std::vector<std::string> dds = {"--domain", std::to_string(v.domain), "--dds-profile", "lan"};
  std::vector<std::string> station_dds = dds;
  std::vector<std::string> robot_env;
  if (v.discovery_server) {
    station_dds.insert(station_dds.end(), {"--discovery-server", server});
    robot_env = {"env", "NAOLOOP_DISCOVERY_SERVER=" + server};
  }
  auto robot_cmd = [&](std::vector<std::string> argv) {
    argv.insert(argv.end(), dds.begin(), dds.end());
    argv.insert(argv.begin(), robot_env.begin(), robot_env.end());
    return net->in_robot(argv);
  };
  auto station_cmd = [&](std::vector<std::string> argv) {
    argv.insert(argv.end(), station_dds.begin(), station_dds.end());
    return net->in_station(argv);
  };
  const netns::LinkCounters before = net->station_link();

  // Declared after the namespaces: the processes end before the namespaces are deleted.
  std::optional<util::ChildProcess> discovery_server;
  if (v.discovery_server) {
    // The Fast DDS Discovery Server of fastdds-tools (what `fastdds discovery` runs), id 0.
    discovery_server.emplace(
        net->in_station({"fast-discovery-server", "-i", "0", "-l", net->station_ip(), "-p", "11811"}));
    const auto banner = discovery_server->read_line(10000ms);
    ASSERT_TRUE(banner.has_value()) << "the discovery server did not start";
    log += *banner + "\n";
  }
  // The robot of `naoloop demo` (and so of station_integration_test.cpp): 640x480 images, no
  // backlash (the accuracy bounds below do not hold yet with the sensing default of 0.15 deg).
  util::ChildProcess sensing(
      robot_cmd({kBin + "/naoloop-sensing", "--robot", kRobot, "--seed", std::to_string(v.seed),
                 "--truth-out", truth_file, "--config-dir", (dir / "robot").string(), "--image-width", "640",
                 "--image-height", "480", "--backlash-deg", "0"}),
      false);
  util::ChildProcess detection(robot_cmd({kBin + "/naoloop-marker-detection", "--robot", kRobot}), false);
  util::ChildProcess solver(station_cmd({kBin + "/naoloop-calibration-solver", "--station-dir",
                                         (dir / "station").string(), "--station-id", "netns-station"}),
                            false);
  util::ChildProcess calibrate(station_cmd({kBin + "/naoloop", "calibrate", "--robot", kRobot, "--poses",
                                            pose_file, "--apply", "--station-dir", (dir / "station").string(),
                                            "--json", json_path, "--station-id", "netns-station"}));
  // While the session runs: who the station discovers, and on which locators.
  const Participants seen = discovered_from_station(*net, station_dds, log);

  const auto deadline = std::chrono::steady_clock::now() + 150s;
  while (std::chrono::steady_clock::now() < deadline) {
    auto line = calibrate.read_line(
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()));
    if (!line) break;
    log += *line + "\n";
  }
  const auto status = calibrate.wait(10000ms);
  const double wall_s = seconds_since(start);
  const netns::LinkCounters after = net->station_link();
  std::cout << "[ across hosts ] " << (v.discovery_server ? "discovery server" : "multicast discovery")
            << ": " << wall_s << " s wall, station veth received " << (after.rx_bytes - before.rx_bytes)
            << " bytes in " << (after.rx_packets - before.rx_packets) << " packets, sent "
            << (after.tx_bytes - before.tx_bytes) << " bytes\n";
  ASSERT_TRUE(status.has_value()) << "naoloop calibrate did not finish";
  ASSERT_EQ(*status, 0);

  // The calibration: accepted, applied, and equal to the hidden truth within its tolerance (the
  // criteria of station_integration_test.cpp: every parameter within 3 of its reported standard
  // deviations, the top camera's ground projection within 5 mm at 1 m and 40 mm at 3 m).
  std::ifstream in(json_path);
  ASSERT_TRUE(in.good()) << "no " << json_path;
  const auto doc = nlohmann::json::parse(in);
  const auto& result = doc["result"];
  EXPECT_TRUE(result["accepted"].get<bool>()) << result["verdict"];
  EXPECT_TRUE(doc["applied"].get<bool>());
  ASSERT_GE(result["parameters"].size(), 20u);
  const calibration::ParamVector truth = rig::load_hidden_parameters(truth_file);
  calibration::ParamVector estimate{};
  double worst_sigmas = 0.0;
  for (const auto& p : result["parameters"]) {
    const auto index = calibration::param_from_name(p["name"].get<std::string>());
    ASSERT_TRUE(index.has_value()) << p["name"];
    estimate[*index] = p["value_rad"].get<double>();
    const double error_deg = std::abs(p["value_rad"].get<double>() - truth[*index]) * 180.0 / M_PI;
    const double sigma_deg = p["stddev_rad"].get<double>() * 180.0 / M_PI;
    worst_sigmas = std::max(worst_sigmas, error_deg / sigma_deg);
    EXPECT_LE(error_deg, 3.0 * sigma_deg) << p["name"] << " (sigma " << sigma_deg << " deg)";
  }
  const auto setup = calibration::CalibrationSetup::load_default();
  const auto ground = calibration::ground_projection_errors(
      setup, kinematics::FeetPlacement{}, kinematics::CameraId::kTop, truth, estimate, {1.0, 3.0});
  std::cout << "[ across hosts ] " << result["samples"] << " samples, rms " << result["rms_reprojection_px"]
            << " px, worst parameter " << worst_sigmas << " sigma, top camera ground error "
            << ground[0].error_m * 1000 << " mm at 1 m, " << ground[1].error_m * 1000 << " mm at 3 m\n";
  EXPECT_LT(ground[0].error_m * 1000, 5.0);
  EXPECT_LT(ground[1].error_m * 1000, 40.0);
  EXPECT_TRUE(fs::exists(dir / "robot" / "offsets.yaml"));  // the robot, across the link, stored them

  // What the station saw of the robot. Fast DDS hands the listener a remote participant's
  // locators already filtered: shared memory alone when the peer is on this host (same host id),
  // else its other locators without SHM. So the robot's participants must show UDPv4 on the
  // robot's veth address only, and the station's own (same namespace) SHM: the filter at work.
  ASSERT_GE(seen.robot.size(), 2u) << "the station did not discover the robot's sensing and detection";
  ASSERT_GE(seen.station.size(), 1u);
  std::set<std::string> station_hosts;
  bool station_on_shm = false;
  for (const auto& p : seen.station) {
    station_hosts.insert(host_id_of_guid(p["guid_prefix"]));
    for (const std::string locator : p["locators"])
      station_on_shm = station_on_shm || locator.rfind("SHM:", 0) == 0;
  }
  EXPECT_EQ(seen.discovery_server, v.discovery_server);
  EXPECT_TRUE(station_on_shm) << "the station's own participants should meet over shared memory";
  for (const auto& p : seen.robot) {
    const std::string name = p["name"];
    EXPECT_EQ(station_hosts.count(host_id_of_guid(p["guid_prefix"])), 0u)
        << name << " has the station's host id (" << p["guid_prefix"] << ")";
    EXPECT_FALSE(p["locators"].empty()) << name;
    for (const std::string locator : p["locators"]) {
      EXPECT_EQ(locator.rfind("UDPv4:[" + net->robot_ip() + "]:", 0), 0u)
          << name << " is reached at " << locator << ", not over UDPv4 on the robot's address "
          << net->robot_ip();
    }
  }
  // Joint and inertial state at 100 Hz alone are far more than this over a session.
  EXPECT_GT(after.rx_bytes - before.rx_bytes, 200u * 1024u) << "the station's veth carried almost nothing";
  EXPECT_LT(wall_s, 90.0);

  sensing.stop();
  detection.stop();
  solver.stop();
  if (discovery_server) discovery_server->stop();
  fs::remove_all(dir);
}

TEST(AcrossHosts, RobotAndStationInTwoNetworkNamespacesCalibrateOverTheLanProfileWithMulticastDiscovery) {
  run_across_hosts({1, 180, false, 2});
}

TEST(AcrossHosts, RobotAndStationInTwoNetworkNamespacesCalibrateThroughADiscoveryServer) {
  run_across_hosts({2, 181, true, 2});
}

}  // namespace
}  // namespace naoloop
