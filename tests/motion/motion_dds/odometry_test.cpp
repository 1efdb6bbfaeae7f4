// naoloop-stability's odometry over DDS (domain 213): two services, one per walking engine picked by
// --engine, fed the same sensor frames and a forward walk request; each publishes naoloop/odometry with
// its engine's name and a pose that moves forward (its own estimate, not the simulator's).
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "motion/motion_dds/sensor_frames.h"
#include "platform/dds/messages.h"
#include "platform/util/child_process.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;
constexpr int kDomain = 213;

struct Seen {
  std::string engine;
  double x_m = 0, y_m = 0, theta_rad = 0, forward_mps = 0;
  std::uint64_t samples = 0;
};

TEST(Odometry, EachEngineByNamePublishesItsOwnForwardEstimate) {
  const std::map<std::string, std::string> engine_of = {{"odo-w", "walk2014"}, {"odo-p", "preview"}};
  std::vector<std::unique_ptr<ChildProcess>> services;
  for (const auto& [robot, engine] : engine_of) {
    services.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{kBin + "/naoloop-stability", "--robot", robot, "--engine", engine,
                                 "--domain", std::to_string(kDomain)},
        false, true));
  }
  dds::Participant participant(dds::DdsOptions{kDomain, "loopback"}, "odometry-test");
  std::mutex mutex;
  std::map<std::string, Seen> seen;
  dds::OdometryReader reader(participant, dds::topics::kOdometry, [&](const msg::Odometry& m, const auto&) {
    std::lock_guard<std::mutex> lock(mutex);
    Seen& s = seen[m.robot_id()];
    s.engine = m.engine();
    s.x_m = m.x_m();
    s.y_m = m.y_m();
    s.theta_rad = m.theta_rad();
    s.forward_mps = m.forward_mps();
    ++s.samples;
  });
  dds::WalkRequestWriter requests(participant, dds::topics::kWalkRequest);
  dds::JointStateWriter joints(participant, dds::topics::kJointState);
  dds::InertialStateWriter inertial(participant, dds::topics::kInertialState);
  dds::FootPressureWriter feet(participant, dds::topics::kFootPressure);
  for (const auto& [robot, engine] : engine_of) {
    msg::WalkRequest r;
    r.robot_id(robot);
    r.request_id(1);
    r.start_cycle(0);
    r.mode(msg::MOTION_WALK);
    r.forward_mps(0.2);
    requests.write(r);
  }
  const auto moved = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    if (seen.size() < engine_of.size()) return false;
    for (const auto& [robot, s] : seen) {
      if (s.x_m < 0.1) return false;
    }
    return true;
  };
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  for (std::uint64_t seq = 1; std::chrono::steady_clock::now() < deadline && !moved(); ++seq) {
    for (const auto& [robot, engine] : engine_of)
      motion_test::write_sensor_frame(joints, inertial, feet, robot, seq);
    std::this_thread::sleep_for(10ms);
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [robot, engine] : engine_of) {
      const auto it = seen.find(robot);
      ASSERT_NE(it, seen.end()) << robot << " published no odometry";
      EXPECT_EQ(it->second.engine, engine);
      EXPECT_GE(it->second.x_m, 0.1) << robot;  // walked forward at 0.2 m/s, by its own estimate
      EXPECT_LT(std::abs(it->second.y_m), 0.05) << robot;
      EXPECT_LT(std::abs(it->second.theta_rad), 0.01) << robot;
      EXPECT_GT(it->second.forward_mps, 0.05) << robot;  // still accelerating towards 0.2 (its limits)
      EXPECT_LE(it->second.forward_mps, 0.2 + 1e-9) << robot;
    }
  }
  for (auto& s : services) EXPECT_EQ(s->stop(SIGTERM, 5000ms), 0);
}

TEST(Odometry, AnUnknownEngineIsRefusedNamingTheKnownOnes) {
  std::string output;
  EXPECT_EQ(test::run({kBin + "/naoloop-stability", "--robot", "x", "--engine", "magic"}, &output), 2)
      << output;
  EXPECT_NE(output.find("walk2014"), std::string::npos) << output;
  EXPECT_NE(output.find("preview"), std::string::npos) << output;
}

}  // namespace
}  // namespace naoloop
