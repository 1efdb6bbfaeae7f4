// The camera above the ground: what it sees is where the kinematic chain puts it, and a ground
// point's pixel leads back to the same ground point.
#include "localization/percepts/ground_camera.h"

#include <gtest/gtest.h>

#include "percepts_test_helpers.h"

namespace naoloop::percepts {
namespace {

using kinematics::CameraId;

TEST(GroundCamera, TheWalkingNaosTopCameraIsAboutHalfAMetreUp) {
  const GroundCamera top = testing::camera_in_stance(CameraId::kTop, {0.0, 0.0});
  const GroundCamera bottom = testing::camera_in_stance(CameraId::kBottom, {0.0, 0.0});
  EXPECT_GT(top.height_m(), 0.45);
  EXPECT_LT(top.height_m(), 0.56);
  EXPECT_LT(bottom.height_m(), top.height_m());
  // The optical axis of the top camera points forward and slightly down (1.2 deg).
  const Eigen::Vector3d axis = top.robot_from_optical.rotation.col(2);
  EXPECT_GT(axis.x(), 0.99);
  EXPECT_LT(axis.z(), 0.0);
}

TEST(GroundCamera, AGroundPointsPixelLeadsBackToIt) {
  for (const CameraId id : {CameraId::kTop, CameraId::kBottom}) {
    const GroundCamera c = testing::camera_in_stance(id, {0.3, 0.2}, {0.01, -0.02, 0.005}, {0.01, 0.02});
    int seen = 0;
    for (double x = 0.0; x < 6.0; x += 0.1) {
      for (double y = -3.0; y <= 3.0; y += 0.1) {
        const auto uv = c.pixel_of_ground({x, y});
        if (!uv) continue;
        ++seen;
        const auto back = c.ground_of_pixel(*uv);
        ASSERT_TRUE(back.has_value());
        EXPECT_NEAR((*back - Eigen::Vector2d(x, y)).norm(), 0.0, 1e-7 * (1 + x * x));
      }
    }
    EXPECT_GT(seen, 10) << kinematics::camera_name(id);
  }
}

TEST(GroundCamera, APixelAboveTheHorizonMeetsNoGround) {
  const GroundCamera top = testing::camera_in_stance(CameraId::kTop, {0.0, 0.0});
  EXPECT_FALSE(top.ground_of_pixel({320.0, 0.0}).has_value());
  EXPECT_TRUE(top.ground_of_pixel({320.0, 479.0}).has_value());
}

}  // namespace
}  // namespace naoloop::percepts
