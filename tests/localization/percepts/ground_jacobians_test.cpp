// The Jacobians of the header against central differences of the projection itself (the camera
// rotated, the torso tilted, the pixel moved, back-projection through the camera model), and the
// classic distance-by-pitch sensitivity.
#include "localization/percepts/ground_jacobians.h"

#include <gtest/gtest.h>

#include "percepts_test_helpers.h"

namespace naoloop::percepts {
namespace {

using kinematics::CameraId;
constexpr double kStep = 1e-6;

struct Case {
  CameraId id;
  std::array<double, 2> head_rad;
  Eigen::Vector2d uv_px;
};

const Case kCases[] = {{CameraId::kTop, {0.0, 0.0}, {320.0, 300.0}},
                       {CameraId::kTop, {0.4, 0.1}, {100.0, 420.0}},
                       {CameraId::kTop, {-0.6, -0.1}, {600.0, 470.0}},
                       {CameraId::kBottom, {0.2, 0.0}, {500.0, 100.0}}};

Eigen::Vector2d ground(const Case& c, std::array<double, 3> correction, std::array<double, 2> tilt,
                       Eigen::Vector2d uv) {
  const auto p = testing::camera_in_stance(c.id, c.head_rad, correction, tilt).ground_of_pixel(uv);
  EXPECT_TRUE(p.has_value());
  return p.value_or(Eigen::Vector2d::Zero());
}

TEST(GroundJacobians, TheCameraRotationJacobianMatchesTheProjection) {
  for (const Case& c : kCases) {
    const GroundCamera cam = testing::camera_in_stance(c.id, c.head_rad);
    const auto g = ground_ray(cam, c.uv_px);
    ASSERT_TRUE(g.has_value());
    const Eigen::Matrix<double, 2, 3> j = jacobian_camera_rotation(cam, *g);
    for (int k = 0; k < 3; ++k) {
      std::array<double, 3> plus{}, minus{};
      plus[k] = kStep;
      minus[k] = -kStep;
      const Eigen::Vector2d numeric =
          (ground(c, plus, {}, c.uv_px) - ground(c, minus, {}, c.uv_px)) / (2 * kStep);
      EXPECT_NEAR((j.col(k) - numeric).norm(), 0.0, 1e-4 * (1 + numeric.norm())) << "axis " << k;
    }
  }
}

TEST(GroundJacobians, TheTorsoTiltJacobianMatchesTheProjection) {
  for (const Case& c : kCases) {
    const GroundCamera cam = testing::camera_in_stance(c.id, c.head_rad);
    const auto g = ground_ray(cam, c.uv_px);
    ASSERT_TRUE(g.has_value());
    const Eigen::Matrix2d j = jacobian_torso_tilt(cam, *g);
    for (int k = 0; k < 2; ++k) {
      std::array<double, 2> plus{}, minus{};
      plus[k] = kStep;
      minus[k] = -kStep;
      const Eigen::Vector2d numeric =
          (ground(c, {}, plus, c.uv_px) - ground(c, {}, minus, c.uv_px)) / (2 * kStep);
      EXPECT_NEAR((j.col(k) - numeric).norm(), 0.0, 1e-4 * (1 + numeric.norm())) << "axis " << k;
    }
  }
}

TEST(GroundJacobians, ThePixelJacobianMatchesTheProjectionWithDistortion) {
  for (const Case& c : kCases) {
    const GroundCamera cam = testing::camera_in_stance(c.id, c.head_rad);
    ASSERT_NE(cam.intrinsics.distortion[0], 0.0);
    const auto g = ground_ray(cam, c.uv_px);
    ASSERT_TRUE(g.has_value());
    const Eigen::Matrix2d j = jacobian_pixel(cam, *g, c.uv_px);
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d step = Eigen::Vector2d::Zero();
      step[k] = 1e-3;
      const Eigen::Vector2d numeric =
          (ground(c, {}, {}, c.uv_px + step) - ground(c, {}, {}, c.uv_px - step)) / 2e-3;
      EXPECT_NEAR((j.col(k) - numeric).norm(), 0.0, 1e-5 * (1 + numeric.norm())) << "pixel axis " << k;
    }
  }
}

TEST(GroundJacobians, DistanceByPitchIsHSquaredPlusDSquaredOverH) {
  // A camera looking straight ahead: the image's middle column lies in its vertical plane.
  GroundCamera cam = testing::camera_in_stance(CameraId::kTop, {0.0, 0.0});
  cam.intrinsics.distortion = {};
  for (const double v : {260.0, 320.0, 400.0, 470.0}) {
    const auto g = ground_ray(cam, {cam.intrinsics.cx_px, v});
    ASSERT_TRUE(g.has_value());
    const Eigen::Vector2d foot = cam.centre_m().head<2>();
    const double d = (g->ground.head<2>() - foot).norm();
    const double h = cam.height_m();
    const Eigen::Matrix<double, 2, 3> j = jacobian_camera_rotation(cam, *g);
    EXPECT_NEAR(j.col(1).norm(), (h * h + d * d) / h, 1e-3 * (h * h + d * d) / h) << "d = " << d;
    EXPECT_LT(j(0, 1), 0.0) << "pitching down brings the point closer";
    // The lateral error of a yaw grows with the distance: d/dyaw = d (to first order).
    EXPECT_NEAR(std::abs(j(1, 2)), d, 0.05 * d);
  }
}

}  // namespace
}  // namespace naoloop::percepts
