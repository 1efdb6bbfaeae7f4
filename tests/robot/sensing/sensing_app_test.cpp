// Each application owns its stop signal: two applications in one process are stopped one by one
// (util::Application, util::StopSignal), and naoloop-sensing picks its robot backend by name
// (robot_backend.h). DDS in this process only (loopback, domains 207 and 208).
#include "robot/sensing/sensing_app.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "calibration/marker_detection/marker_detection_app.h"
#include "platform/dds/messages.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_signal.h"
#include "robot/sensing/robot_backend.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Runs an application on a thread of its own; finished() once its run() has returned.
class Running {
 public:
  explicit Running(util::Application& app)
      : thread_([this, &app] {
          try {
            app.run();
          } catch (const std::exception& e) {
            failure_ = e.what();
          }
          finished_ = true;
        }) {}
  ~Running() { thread_.join(); }
  bool finished() const { return finished_; }
  bool finishes_within(std::chrono::milliseconds timeout) const {
    const auto deadline = Clock::now() + timeout;
    while (!finished_ && Clock::now() < deadline) std::this_thread::sleep_for(5ms);
    return finished_;
  }
  std::string failure() const { return failure_; }

 private:
  std::atomic<bool> finished_{false};
  std::string failure_;  // written before finished_, read after
  std::thread thread_;
};

// Joint state samples received per robot id.
class JointStateCounter {
 public:
  explicit JointStateCounter(dds::Participant& participant)
      : reader_(participant, dds::topics::kJointState, [this](const msg::JointState& m, const auto&) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++count_[m.robot_id()];
        }) {}
  int count(const std::string& robot) {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_[robot];
  }
  // Waits until `robot` has published `more` samples beyond those counted now.
  bool grows(const std::string& robot, int more, std::chrono::milliseconds timeout) {
    const int start = count(robot);
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (count(robot) >= start + more) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, int> count_;
  dds::JointStateReader reader_;  // last: its callback uses the members above
};

sensing::SensingConfig sim_robot(const std::string& robot_id, const std::string& config_dir) {
  sensing::SensingConfig config;
  config.robot_id = robot_id;
  config.config_dir = config_dir;
  config.sim.image_rate_hz = 0.0;  // no rendering: only the joint and inertial state matter here
  return config;
}

TEST(TwoApplications, StoppingOneSensingAppLeavesTheOtherPublishingUntilItIsStopped) {
  const dds::DdsOptions options(207, "loopback");
  const std::string dir = ::testing::TempDir() + "/two_sensing_apps";
  sensing::SensingApp a(options, sim_robot("nao-a", dir + "/a"));
  sensing::SensingApp b(options, sim_robot("nao-b", dir + "/b"));
  dds::Participant observer(options, "two-apps-observer");
  JointStateCounter heard(observer);
  Running running_a(a);
  Running running_b(b);
  ASSERT_TRUE(heard.grows("nao-a", 10, 15s)) << running_a.failure();
  ASSERT_TRUE(heard.grows("nao-b", 10, 15s)) << running_b.failure();

  a.stop();
  EXPECT_TRUE(running_a.finishes_within(2000ms));
  EXPECT_TRUE(heard.grows("nao-b", 30, 3s)) << "the other robot stopped publishing with the first";
  EXPECT_FALSE(running_b.finished());
  const int a_after_stop = heard.count("nao-a");
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(heard.count("nao-a"), a_after_stop) << "the stopped robot still publishes";

  b.stop();
  EXPECT_TRUE(running_b.finishes_within(2000ms));
  EXPECT_EQ(running_a.failure(), "");
  EXPECT_EQ(running_b.failure(), "");
}

TEST(TwoApplications, StoppingOneMarkerDetectionLeavesTheOtherRunning) {
  const dds::DdsOptions options(208, "loopback");
  marker_detection::MarkerDetectionApp first(options, {});
  marker_detection::MarkerDetectionApp second(options, {});
  Running running_first(first);
  Running running_second(second);
  std::this_thread::sleep_for(100ms);
  first.stop();
  EXPECT_TRUE(running_first.finishes_within(1000ms));
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(running_second.finished());
  second.stop();
  EXPECT_TRUE(running_second.finishes_within(1000ms));
}

TEST(TwoApplications, AStopBeforeRunEndsTheStartUpAtOnce) {
  // stop() before run(): the backend's robot-id check (at least 2.5 s) does not wait.
  sensing::SensingApp app(dds::DdsOptions(207, "loopback"), sim_robot("nao-c", ::testing::TempDir() + "/c"));
  app.stop();
  const auto start = Clock::now();
  app.run();
  EXPECT_LT(Clock::now() - start, 2000ms);
}

TEST(RobotBackend, TheBuildOffersSimFirstAndRefusesWhatItCannotRun) {
  const auto names = sensing::robot_backend_names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "sim");
  sensing::SensingConfig config;
  config.robot_id = "nao-1";
  EXPECT_NO_THROW(sensing::check_robot_backend(config));
  config.backend = "mars-rover";
  EXPECT_THROW(sensing::check_robot_backend(config), util::InputError);
  config.backend = "physics";
  config.rate_hz = 90.0;  // not whole 2 ms steps (physics), or no physics backend in this build
  EXPECT_THROW(sensing::SensingApp(dds::DdsOptions(207, "loopback"), config), util::InputError);
#ifdef NAOLOOP_HAVE_PHYSICS
  config.rate_hz = 100.0;
  EXPECT_NO_THROW(sensing::check_robot_backend(config));
#endif
}

}  // namespace
}  // namespace naoloop
