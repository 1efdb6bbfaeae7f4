#include "motion/walk/leg_ik.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace naoloop::walk {
namespace {

using kinematics::Transformd;

double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Transformd flat_sole(double x, double y, double z, double yaw) {
  Transformd t;
  t.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation = {x, y, z};
  return t;
}

TEST(LegIk, RoundTripThroughForwardKinematics) {
  const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  const LegIk ik(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    LegAngles truth;
    truth.left_rad = {0.3 * u(rng),       0.2 * u(rng),        -0.5 + 0.4 * u(rng),
                      1.0 + 0.5 * u(rng), -0.5 + 0.3 * u(rng), 0.15 * u(rng)};
    truth.right_rad = {truth.left_rad[0],  0.2 * u(rng),        -0.5 + 0.4 * u(rng),
                       1.0 + 0.5 * u(rng), -0.5 + 0.3 * u(rng), 0.15 * u(rng)};
    const auto soles = ik.soles_in_torso(truth);
    const LegIkResult r = ik.solve(soles[0], soles[1], nullptr);
    ASSERT_TRUE(r.converged) << "trial " << trial << " residual " << r.max_residual;
    EXPECT_EQ(r.angles.left_rad[0], r.angles.right_rad[0]);  // one HipYawPitch
    const auto back = ik.soles_in_torso(r.angles);
    for (int leg = 0; leg < 2; ++leg) {
      EXPECT_LT((back[leg].translation - soles[leg].translation).norm(), 1e-6) << "trial " << trial;
      EXPECT_LT(rotation_error(back[leg].rotation, soles[leg].rotation), 1e-6) << "trial " << trial;
    }
  }
}

TEST(LegIk, MirroredFlatSolesWithOppositeYawsAreMetExactly) {
  const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  const LegIk ik(model);
  for (double yaw : {0.0, 0.1, 0.2, 0.3, -0.2}) {
    for (double x : {-0.05, 0.0, 0.04}) {
      const Transformd left = flat_sole(x, 0.06, -0.3, yaw), right = flat_sole(x, -0.06, -0.3, -yaw);
      const LegIkResult r = ik.solve(left, right, nullptr);
      ASSERT_TRUE(r.converged) << "yaw " << yaw << " x " << x << ": " << r.max_residual;
      const auto back = ik.soles_in_torso(r.angles);
      EXPECT_LT((back[0].translation - left.translation).norm(), 1e-6);
      EXPECT_LT((back[1].translation - right.translation).norm(), 1e-6);
      EXPECT_LT(rotation_error(back[0].rotation, left.rotation), 1e-6) << "yaw " << yaw;
      EXPECT_LT(rotation_error(back[1].rotation, right.rotation), 1e-6) << "yaw " << yaw;
    }
  }
}

TEST(LegIk, StaggeredSolesMeetPositionsTiltAndRelativeYaw) {
  const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  const LegIk ik(model);
  LegAngles previous;
  const LegAngles* start = nullptr;
  for (double yaw : {0.0, 0.1, 0.2, 0.3, -0.2}) {
    for (double dx : {-0.05, 0.0, 0.04}) {
      const Transformd left = flat_sole(dx, 0.05, -0.085 - 0.23 + 0.02, yaw);
      const Transformd right = flat_sole(-dx, -0.06, -0.085 - 0.23, -yaw);
      const LegIkResult r = ik.solve(left, right, start);
      ASSERT_TRUE(r.converged) << "yaw " << yaw << " dx " << dx << ": " << r.max_residual;
      const auto back = ik.soles_in_torso(r.angles);
      EXPECT_LT((back[0].translation - left.translation).norm(), 1e-6);
      EXPECT_LT((back[1].translation - right.translation).norm(), 1e-6);
      for (int leg = 0; leg < 2; ++leg) EXPECT_NEAR(back[leg].rotation(2, 2), 1.0, 1e-12);  // flat
      const double relative = rotation_error(back[1].rotation, back[0].rotation);
      EXPECT_NEAR(relative, std::abs(2 * yaw), 1e-6);
      EXPECT_LT(rotation_error(back[0].rotation, left.rotation), 0.03);  // the mean yaw, given up
      previous = r.angles;
      start = &previous;
    }
  }
}

TEST(LegIk, SameYawOnBothSolesKeepsTheRelativeYaw) {
  // One HipYawPitch cannot yaw both soles the same way: the relative yaw (0) and the positions are
  // met, the mean yaw is given up.
  const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  const LegIk ik(model);
  const Transformd left = flat_sole(0.0, 0.05, -0.3, 0.2), right = flat_sole(0.0, -0.05, -0.3, 0.2);
  const LegIkResult r = ik.solve(left, right, nullptr);
  ASSERT_TRUE(r.converged);
  const auto back = ik.soles_in_torso(r.angles);
  EXPECT_LT((back[0].translation - left.translation).norm(), 1e-6);
  EXPECT_LT(rotation_error(back[0].rotation, back[1].rotation), 1e-6);
  EXPECT_GT(rotation_error(back[0].rotation, left.rotation), 0.1);
}

}  // namespace
}  // namespace naoloop::walk
