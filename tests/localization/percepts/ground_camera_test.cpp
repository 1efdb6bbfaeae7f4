// The camera above the ground: what it sees is where the kinematic chain puts it, and a ground
// point's pixel leads back to the same ground point.
#include "localization/percepts/ground_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <optional>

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

// The camera from what a walking robot measures (robot_from_optical_measured).
constexpr std::array<double, 2> kHeadRad{0.2, 0.3};
constexpr std::array<double, 3> kNoCorrection{};

kinematics::Transformd measured(const std::array<double, 6>& left, const std::array<double, 6>& right,
                                std::array<double, 2> board_rp, std::optional<kinematics::Leg> support) {
  return robot_from_optical_measured(testing::nao(), CameraId::kTop, left.data(), right.data(),
                                     kHeadRad.data(), kNoCorrection.data(), board_rp.data(), support);
}

kinematics::Transformd in_stance(const std::array<double, 6>& leg, std::array<double, 2> tilt_rp) {
  return robot_from_optical_in_stance(testing::nao(), CameraId::kTop, leg.data(), kHeadRad.data(),
                                      kNoCorrection.data(), tilt_rp.data());
}

void expect_same(const kinematics::Transformd& a, const kinematics::Transformd& b, double tolerance) {
  EXPECT_LT((a.translation - b.translation).norm(), tolerance);
  EXPECT_LT(Eigen::AngleAxisd(a.rotation.transpose() * b.rotation).angle(), tolerance);
}

TEST(GroundCamera, AnUprightStanceMeasuredIsTheStanceItself) {
  const auto& leg = testing::kWalkLegRad;
  expect_same(measured(leg, leg, {0.0, 0.0}, kinematics::Leg::kLeft), in_stance(leg, {0.0, 0.0}), 1e-9);
  expect_same(measured(leg, leg, {0.0, 0.0}, std::nullopt), in_stance(leg, {0.0, 0.0}), 1e-9);
}

TEST(GroundCamera, ALeanTheLegsMakeIsNotCountedTwice) {
  // Hips bent further: the torso leans forward over flat feet, and the inertial board reads that lean.
  const std::array<double, 6> leaning{0.0, 0.0, -0.60, 0.9, -0.45, 0.0};
  const Eigen::Matrix3d torso = testing::nao().torso_in_sole(kinematics::Leg::kLeft, leaning.data()).rotation;
  const double lean_rad = std::asin(-torso(2, 0));
  ASSERT_GT(lean_rad, 0.1);
  const kinematics::Transformd truth = in_stance(leaning, {0.0, 0.0});  // the chain of the flat foot
  expect_same(measured(leaning, leaning, {0.0, lean_rad}, kinematics::Leg::kLeft), truth, 1e-9);
  // The stance with the board's tilt on top leans twice: the camera looks that much lower.
  const kinematics::Transformd twice = in_stance(leaning, {0.0, lean_rad});
  EXPECT_NEAR(Eigen::AngleAxisd(twice.rotation.transpose() * truth.rotation).angle(), lean_rad, 1e-9);
}

TEST(GroundCamera, TheSupportFootsChainPlacesTheCameraNotTheSwingFoots) {
  const auto& stance = testing::kWalkLegRad;
  const std::array<double, 6> swing{0.0, 0.0, -0.75, 1.3, -0.55, 0.0};  // the right foot lifted
  const kinematics::Transformd truth = in_stance(stance, {0.0, 0.0});
  expect_same(measured(stance, swing, {0.0, 0.0}, kinematics::Leg::kLeft), truth, 1e-9);
  expect_same(measured(stance, swing, {0.0, 0.0}, std::nullopt), truth, 1e-9);  // the lower sole
  // The swing leg's chain, taken for the support's, tilts and lowers the camera.
  const kinematics::Transformd wrong = measured(stance, swing, {0.0, 0.0}, kinematics::Leg::kRight);
  EXPECT_GT((wrong.translation - truth.translation).norm(), 0.01);
}

TEST(GroundCamera, AFootThatIsNotFlatLeavesTheTiltToTheInertialBoard) {
  const auto& leg = testing::kWalkLegRad;
  const std::array<double, 2> board{0.0, 0.35};  // 20 deg forward: the robot tips over its toes
  const kinematics::Transformd c = measured(leg, leg, board, kinematics::Leg::kLeft);
  const Eigen::Matrix3d expected =
      kinematics::rotation_y(board[1]) * kinematics::rotation_x(board[0]) *
      testing::nao().optical_in_torso(CameraId::kTop, kHeadRad.data(), kNoCorrection.data()).rotation;
  EXPECT_LT(Eigen::AngleAxisd(c.rotation.transpose() * expected).angle(), 1e-9);
  // Within the agreement the chain's tilt stands.
  const std::array<double, 2> close{0.05, -0.05};
  expect_same(measured(leg, leg, close, kinematics::Leg::kLeft), in_stance(leg, {0.0, 0.0}), 1e-9);
}

}  // namespace
}  // namespace naoloop::percepts
