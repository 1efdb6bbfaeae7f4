// naoloop-localization's ball on the wire: the frame's balls (and only they) become sightings, a
// ball that is not one is refused naming it, and the filter's estimate goes out field by field.
#include <gtest/gtest.h>

#include <cmath>

#include "self_localization/localization_wire.h"

namespace naoloop::self_localization {
namespace {

msg::FieldFeature feature(msg::FieldFeatureType type, double x_m, double y_m) {
  msg::FieldFeature f;
  f.type(type);
  f.x_m(x_m);
  f.y_m(y_m);
  f.covariance_m2({0.01, 0.001, 0.001, 0.02});
  return f;
}

TEST(BallWire, TheFramesBallsAndOnlyThemBecomeSightings) {
  msg::FieldFeatures m;
  m.features().push_back(feature(msg::FEATURE_L_CORNER, 2.0, 1.0));
  m.features().push_back(feature(msg::FEATURE_BALL, 1.5, -0.25));
  m.features().push_back(feature(msg::FEATURE_LINE, 0.5, 0.0));
  std::string why;
  const auto balls = balls_from_wire(m, &why);
  ASSERT_TRUE(balls.has_value()) << why;
  ASSERT_EQ(balls->size(), 1u);
  EXPECT_EQ((*balls)[0].robot_m, Eigen::Vector2d(1.5, -0.25));
  EXPECT_DOUBLE_EQ((*balls)[0].covariance_m2(1, 1), 0.02);
  EXPECT_DOUBLE_EQ((*balls)[0].covariance_m2(0, 1), 0.001);
}

TEST(BallWire, ABallThatIsNotOneIsRefusedNamingIt) {
  msg::FieldFeatures m;
  m.features().push_back(feature(msg::FEATURE_LINE, 0.5, 0.0));
  m.features().push_back(feature(msg::FEATURE_BALL, std::nan(""), 0.0));
  std::string why;
  EXPECT_FALSE(balls_from_wire(m, &why).has_value());
  EXPECT_NE(why.find("feature 1 (ball)"), std::string::npos) << why;
  msg::FieldFeatures flat;
  auto f = feature(msg::FEATURE_BALL, 1.0, 0.0);
  f.covariance_m2({1.0, 2.0, 2.0, 1.0});
  flat.features().push_back(f);
  EXPECT_FALSE(balls_from_wire(flat, &why).has_value());
}

TEST(BallWire, TheEstimateGoesOutFieldByField) {
  ball_filter::BallEstimate e;
  e.known = true;
  e.position_m = {1.25, -0.5};
  e.velocity_mps = {0.25, 0.125};
  e.position_covariance_m2 << 0.01, 0.002, 0.002, 0.03;
  e.age_s = 0.2;
  e.sightings = 7;
  const msg::BallEstimate m = ball_estimate_to_wire("nao-3", 123, e);
  EXPECT_EQ(m.robot_id(), "nao-3");
  EXPECT_EQ(m.stamp_ns(), 123u);
  EXPECT_TRUE(m.known());
  EXPECT_DOUBLE_EQ(m.x_m(), 1.25);
  EXPECT_DOUBLE_EQ(m.y_m(), -0.5);
  EXPECT_DOUBLE_EQ(m.vx_mps(), 0.25);
  EXPECT_DOUBLE_EQ(m.vy_mps(), 0.125);
  EXPECT_DOUBLE_EQ(m.covariance_m2()[1], 0.002);
  EXPECT_DOUBLE_EQ(m.covariance_m2()[3], 0.03);
  EXPECT_DOUBLE_EQ(m.age_s(), 0.2);
  EXPECT_EQ(m.sightings(), 7u);
}

}  // namespace
}  // namespace naoloop::self_localization
