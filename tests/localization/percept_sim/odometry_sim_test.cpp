// The simulated odometry: exact without noise, and its hidden scale error and drift show over a walk.
#include "localization/percept_sim/odometry_sim.h"

#include <gtest/gtest.h>

namespace naoloop::percept_sim {
namespace {

TEST(OdometrySim, WithoutNoiseItReportsTheTrueMotion) {
  OdometrySimulator odo({0.0, 0.0, 0.0, 0.0, 0.0}, 1);
  const field::FieldPose d = odo.report({0.02, -0.01, 0.03});
  EXPECT_DOUBLE_EQ(d.x_m, 0.02);
  EXPECT_DOUBLE_EQ(d.y_m, -0.01);
  EXPECT_DOUBLE_EQ(d.theta_rad, 0.03);
}

TEST(OdometrySim, ItsScaleErrorAndDriftShowOverAWalk) {
  OdometryNoise noise;
  OdometrySimulator odo(noise, 3);
  double x = 0.0, theta = 0.0;
  for (int i = 0; i < 500; ++i) {  // 10 m straight ahead
    const field::FieldPose d = odo.report({0.02, 0.0, 0.0});
    x += d.x_m;
    theta += d.theta_rad;
  }
  EXPECT_NEAR(x, 10.0 * (1 + noise.scale_error), 0.1);  // noise: 0.022 m standard deviation
  EXPECT_NEAR(theta, 10.0 * noise.drift_rad_per_m, 0.05);
}

TEST(OdometrySim, TheSameSeedReportsTheSame) {
  OdometrySimulator a({}, 9), b({}, 9);
  for (int i = 0; i < 10; ++i) {
    EXPECT_DOUBLE_EQ(a.report({0.02, 0.01, 0.05}).theta_rad, b.report({0.02, 0.01, 0.05}).theta_rad);
  }
}

}  // namespace
}  // namespace naoloop::percept_sim
