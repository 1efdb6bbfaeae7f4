// What the robots' cameras see of the match world: the ball ahead, hidden behind another robot, each
// robot's own camera offsets.
#include "motion/match_world/world_cameras.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calibration/camera/pinhole_camera.h"
#include "calibration/rig/template_robot.h"
#include "match_world_test_support.h"

namespace naoloop::match_world {
namespace {

using kinematics::CameraId;
using testing::test_config;

constexpr int kWidthPx = 320, kHeightPx = 240;

TEST(WorldCameras, ARobotSeesTheBallAheadOfItNearTheImagesMiddle) {
  MatchWorldConfig config = test_config(2);
  config.robots = {{-1.0, 0.0, 0.0}, {-1.0, 2.0, 0.0}};
  config.ball_x_m = 1.0;  // 2 m ahead of robot 1
  MatchWorld world(config);
  const WorldCameras cameras(world, kWidthPx, kHeightPx);
  const WorldTruth truth = world.truth();
  const kinematics::Transformd top = cameras.field_from_optical(truth, 0, CameraId::kTop);
  EXPECT_NEAR(top.translation.x(), -1.0, 0.1);
  EXPECT_NEAR(top.translation.z(), 0.51, 0.05);  // a standing NAO's top camera
  EXPECT_GT(top.rotation.col(2).x(), 0.95);      // looking along +x
  const field_render::FieldFrame frame = cameras.render(truth, 0, CameraId::kTop, 1);
  ASSERT_EQ(frame.bgr.cols, kWidthPx);
  ASSERT_TRUE(frame.truth.ball.has_value());
  EXPECT_NEAR(frame.truth.ball->uv_px.x(), 0.5 * kWidthPx, 0.1 * kWidthPx);
  // The other robot stands 2 m to the left: it is in the scene, the viewer itself is not.
  const field_render::FieldScene scene = cameras.scene_seen_by(truth, 0);
  ASSERT_EQ(scene.robots.size(), 1u);
  EXPECT_NEAR(scene.robots[0].position_m.y(), 2.0, 0.05);
}

TEST(WorldCameras, ARobotInBetweenHidesTheBall) {
  MatchWorldConfig config = test_config(2);
  config.robots = {{-1.0, 0.0, 0.0}, {-0.3, 0.0, M_PI}};
  config.ball_x_m = 1.0;
  MatchWorld world(config);
  const WorldCameras cameras(world, kWidthPx, kHeightPx);
  const field_render::FieldFrame frame = cameras.render(world.truth(), 0, CameraId::kTop, 1);
  EXPECT_FALSE(frame.truth.ball.has_value());
  // From the robot in between, facing the other way, the ball is behind: not seen either.
  EXPECT_FALSE(cameras.render(world.truth(), 1, CameraId::kTop, 1).truth.ball.has_value());
}

TEST(WorldCameras, EachRobotHasItsOwnHiddenCameraOffsets) {
  MatchWorldConfig config = test_config(2);
  config.robots = {{-1.0, 0.0, 0.0}, {-1.0, 2.0, 0.0}};
  MatchWorld world(config);
  const WorldCameras cameras(world, kWidthPx, kHeightPx);
  const WorldTruth truth = world.truth();
  // The two stand alike: their cameras' orientations differ by their offsets (up to 2 deg a
  // parameter) and by how each stands (well under that).
  const Eigen::Matrix3d a = cameras.field_from_optical(truth, 0, CameraId::kTop).rotation;
  const Eigen::Matrix3d b = cameras.field_from_optical(truth, 1, CameraId::kTop).rotation;
  const double angle_rad = Eigen::AngleAxisd(a.transpose() * b).angle();
  EXPECT_GT(angle_rad, 0.1 * M_PI / 180.0);
  EXPECT_LT(angle_rad, 6.0 * M_PI / 180.0);
}

// Brightness (B + G + R) of the image around a pixel, a 5 x 5 window.
double brightness_at(const cv::Mat& bgr, const Eigen::Vector2d& uv_px) {
  const int u = static_cast<int>(std::lround(uv_px.x())), v = static_cast<int>(std::lround(uv_px.y()));
  double sum = 0.0;
  for (int dv = -2; dv <= 2; ++dv) {
    for (int du = -2; du <= 2; ++du) {
      const cv::Vec3b& p = bgr.at<cv::Vec3b>(v + dv, u + du);
      sum += p[0] + p[1] + p[2];
    }
  }
  return sum / 25.0;
}

// Where a point of the field appears in robot 0's top image, at 320 x 240.
Eigen::Vector2d pixel_of(const WorldCameras& cameras, const WorldTruth& truth,
                         const Eigen::Vector3d& field_m) {
  const auto intrinsics =
      camera::load_camera(camera::default_camera_path(), "top").scaled_to(kWidthPx, kHeightPx);
  return intrinsics.project(cameras.field_from_optical(truth, 0, CameraId::kTop).inverse() * field_m);
}

// A walker crossing robot 0's view from its left towards the ball on its right: the image shows it
// where it has walked to, and no longer where it started.
TEST(WorldCameras, AWalkingOpponentIsSeenWhereItHasWalked) {
  MatchWorldConfig config = test_config(1);
  config.robots = {{-1.0, 0.0, 0.0}};
  config.opponents = Opponents::kWalking;
  config.opponent_poses = {{1.5, 0.9, -M_PI / 2}};  // facing the ball
  config.ball_x_m = 1.5;
  config.ball_y_m = -1.5;
  MatchWorld world(config);
  const WorldCameras cameras(world, kWidthPx, kHeightPx);
  const WorldTruth before = world.truth();
  for (int k = 0; k < testing::cycles_for(config, 6.0); ++k) world.step_cycle();
  const WorldTruth after = world.truth();
  const FieldPose& now = after.opponents.at(0);
  ASSERT_NEAR(now.y_m, 0.9 - 6.0 * 0.15, 0.01);  // in front of the robot now
  const field_render::FieldScene scene = cameras.scene_seen_by(after, 0);
  ASSERT_EQ(scene.robots.size(), 1u);
  EXPECT_EQ(scene.robots[0].position_m, Eigen::Vector2d(now.x_m, now.y_m));
  const cv::Mat first = cameras.render(before, 0, CameraId::kTop, 1).bgr;
  const cv::Mat second = cameras.render(after, 0, CameraId::kTop, 1).bgr;
  // The walker's (white) body 0.15 m above the floor, against the green carpet behind it.
  const Eigen::Vector2d was_px = pixel_of(cameras, before, Eigen::Vector3d(1.5 - 0.12, 0.9, 0.15));
  const Eigen::Vector2d is_px = pixel_of(cameras, after, Eigen::Vector3d(now.x_m - 0.12, now.y_m, 0.15));
  ASSERT_GT(is_px.x() - was_px.x(), 40.0);  // it crossed from the left towards the middle
  for (const Eigen::Vector2d& uv : {was_px, is_px}) {
    ASSERT_TRUE(uv.x() > 3 && uv.x() < kWidthPx - 3 && uv.y() > 3 && uv.y() < kHeightPx - 3)
        << uv.transpose();
  }
  EXPECT_GT(brightness_at(second, is_px), brightness_at(first, is_px) + 150.0);
  EXPECT_GT(brightness_at(first, was_px), brightness_at(second, was_px) + 150.0);
}

// What a calibration rig is given to be robot k: the rig's draw for seed + k, cameras only.
TEST(WorldCameras, TheHiddenParametersOfARobotAreTheRigsCameraCorrectionsForItsSeed) {
  constexpr std::uint64_t kSeed = 7;
  for (int robot = 0; robot < 3; ++robot) {
    const calibration::ParamVector drawn =
        rig::draw_hidden_parameters(kSeed + static_cast<std::uint64_t>(robot));
    const calibration::ParamVector hidden = hidden_parameters(kSeed, robot);
    double camera_sum_rad = 0.0;
    for (int p = 0; p < calibration::kNumParams; ++p) {
      const auto i = static_cast<std::size_t>(p);
      if (calibration::is_camera_param(p)) {
        EXPECT_EQ(hidden[i], drawn[i]) << calibration::kParamNames[i];
        camera_sum_rad += std::abs(hidden[i]);
      } else {
        EXPECT_EQ(hidden[i], 0.0)
            << calibration::kParamNames[i];  // the physics NAO's joints and IMU read true
      }
    }
    EXPECT_GT(camera_sum_rad, 0.0);
  }
}

}  // namespace
}  // namespace naoloop::match_world
