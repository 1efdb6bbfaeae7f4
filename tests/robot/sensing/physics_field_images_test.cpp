// The physics backend's cameras see the field: a MuJoCo NAO standing on the field publishes both
// cameras' images, and the field feature service finds in them what the robot stands before, as
// far off as the robot's hidden camera offsets (up to 2 deg, the template rig's) put it. DDS in
// this process only (loopback, domain 197).
#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <mutex>
#include <thread>

#include "localization/feature_detection/feature_detection_app.h"
#include "localization/field/field_pose.h"
#include "robot/sensing/sensing_app.h"
#include "support/running_app.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

TEST(PhysicsFieldImages, TheFieldFeatureServiceFindsThePenaltyMarkTheStandingRobotFaces) {
  const dds::DdsOptions options(197, "loopback");
  sensing::SensingConfig robot;
  robot.backend = "physics";
  robot.robot_id = "nao-phys";
  robot.duplicate_check_s = 0.5;
  robot.physics.field_image_rate_hz = 4.0;
  robot.physics.field_start = {-2.0, 0.0, field::kPi};  // facing the own goal: the mark 1.2 m ahead
  sensing::SensingApp sensing_app(options, robot);
  feature_detection::FeatureDetectionConfig service;
  service.robot_id = "nao-phys";
  feature_detection::FeatureDetectionApp features_app(options, service);
  dds::Participant observer(options, "physics-field-observer");
  std::mutex mutex;
  std::vector<msg::FieldFeatures> heard;
  dds::FieldFeaturesReader reader(observer, dds::topics::kFieldFeatures,
                                  [&](const msg::FieldFeatures& m, const auto&) {
                                    std::lock_guard<std::mutex> lock(mutex);
                                    heard.push_back(m);
                                  });
  test::RunningApp running_robot(sensing_app);
  test::RunningApp running_service(features_app);

  double best_m = std::numeric_limits<double>::infinity();
  int lines = 0;
  const auto deadline = Clock::now() + 30s;
  while (Clock::now() < deadline && !(best_m < 0.25 && lines >= 4)) {
    std::this_thread::sleep_for(200ms);
    std::lock_guard<std::mutex> lock(mutex);
    for (const msg::FieldFeatures& m : heard) {
      for (const msg::FieldFeature& f : m.features()) {
        lines += f.type() == msg::FEATURE_LINE;
        if (f.type() != msg::FEATURE_PENALTY_MARK) continue;
        best_m = std::min(best_m, std::hypot(f.x_m() - 1.2, f.y_m()));
      }
    }
  }
  features_app.stop();
  sensing_app.stop();
  EXPECT_LT(best_m, 0.25) << running_robot.failure() << running_service.failure();
  EXPECT_GE(lines, 4);
}

}  // namespace
}  // namespace naoloop
