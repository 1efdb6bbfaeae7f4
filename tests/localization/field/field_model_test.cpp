// The field model: the league's field has the features a camera finds on it, where the rules put
// them, with the orientations the README defines.
#include "localization/field/field_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::field {
namespace {

constexpr double kPi = 3.14159265358979323846;

const FieldPoint* find(const FieldModel& m, FeatureType type, double x_m, double y_m) {
  for (const FieldPoint& p : m.points_of(type)) {
    if ((p.position_m - Eigen::Vector2d(x_m, y_m)).norm() < 1e-9) return &p;
  }
  return nullptr;
}

double angle_difference(double a, double b) { return std::remainder(a - b, 2 * kPi); }

TEST(FieldModel, TheLeaguesFieldHasItsFeatureCounts) {
  const FieldModel m{FieldDimensions{}};
  EXPECT_EQ(m.segments().size(), 17u);
  EXPECT_EQ(m.points_of(FeatureType::kLCorner).size(), 12u);
  EXPECT_EQ(m.points_of(FeatureType::kTJunction).size(), 10u);
  EXPECT_EQ(m.points_of(FeatureType::kXCross).size(), 2u);
  EXPECT_EQ(m.points_of(FeatureType::kCentreCircle).size(), 1u);
  EXPECT_EQ(m.points_of(FeatureType::kPenaltyMark).size(), 2u);
  EXPECT_EQ(m.points_of(FeatureType::kGoalPost).size(), 4u);
  EXPECT_EQ(m.points().size(), 31u);
}

TEST(FieldModel, FeaturesSitWhereTheRulesPutThem) {
  const FieldModel m{FieldDimensions{}};
  EXPECT_NE(find(m, FeatureType::kPenaltyMark, -3.2, 0.0), nullptr);
  EXPECT_NE(find(m, FeatureType::kPenaltyMark, 3.2, 0.0), nullptr);
  EXPECT_NE(find(m, FeatureType::kGoalPost, 4.5, 0.8), nullptr);
  EXPECT_NE(find(m, FeatureType::kGoalPost, -4.5, -0.8), nullptr);
  EXPECT_NE(find(m, FeatureType::kXCross, 0.0, 0.75), nullptr);
  EXPECT_NE(find(m, FeatureType::kLCorner, -2.85, 2.0), nullptr);  // penalty area front corner
  EXPECT_NE(find(m, FeatureType::kLCorner, 3.9, -1.1), nullptr);   // goal area front corner
  EXPECT_NE(find(m, FeatureType::kTJunction, -4.5, 1.1), nullptr);
  EXPECT_NE(find(m, FeatureType::kTJunction, 0.0, -3.0), nullptr);
  EXPECT_DOUBLE_EQ(m.centre_circle_radius_m(), 0.75);
}

TEST(FieldModel, IntersectionsPointAsTheReadmeSays) {
  const FieldModel m{FieldDimensions{}};
  // Field corner at the own goal, left: into the field, between +x and -y.
  EXPECT_NEAR(angle_difference(find(m, FeatureType::kLCorner, -4.5, 3.0)->orientation_rad, -kPi / 4), 0,
              1e-12);
  // Halfway line on the left side line: the stem points to -y.
  EXPECT_NEAR(angle_difference(find(m, FeatureType::kTJunction, 0.0, 3.0)->orientation_rad, -kPi / 2), 0,
              1e-12);
  // The penalty area on the opponent goal line: the stem points to -x.
  EXPECT_NEAR(angle_difference(find(m, FeatureType::kTJunction, 4.5, 2.0)->orientation_rad, kPi), 0, 1e-12);
  // Own penalty area's front left corner: arms towards -x and -y.
  EXPECT_NEAR(angle_difference(find(m, FeatureType::kLCorner, -2.85, 2.0)->orientation_rad, -3 * kPi / 4), 0,
              1e-12);
  EXPECT_DOUBLE_EQ(orientation_period_rad(FeatureType::kXCross), kPi / 2);
  EXPECT_TRUE(has_orientation(FeatureType::kTJunction));
  EXPECT_FALSE(has_orientation(FeatureType::kGoalPost));
}

TEST(FieldModel, TheFieldIsPointSymmetricAboutTheCentre) {
  const FieldModel m{FieldDimensions{}};
  for (const FieldPoint& p : m.points()) {
    const FieldPoint* mirrored = find(m, p.type, -p.position_m.x(), -p.position_m.y());
    ASSERT_NE(mirrored, nullptr) << feature_name(p.type) << " at " << p.position_m.transpose();
    if (has_orientation(p.type) && p.type != FeatureType::kXCross) {
      EXPECT_NEAR(angle_difference(mirrored->orientation_rad, p.orientation_rad + kPi), 0, 1e-12);
    }
  }
}

TEST(FieldModel, TheNearestLinePointIsOnALineOrTheCircle) {
  const FieldModel m{FieldDimensions{}};
  EXPECT_NEAR((m.nearest_line_point({1.0, 2.9}) - Eigen::Vector2d(1.0, 3.0)).norm(), 0, 1e-12);
  EXPECT_NEAR((m.nearest_line_point({0.05, 0.1}) - Eigen::Vector2d(0.0, 0.1)).norm(), 0, 1e-12);
  const Eigen::Vector2d on_circle = m.nearest_line_point({0.6, 0.6});
  EXPECT_NEAR(on_circle.norm(), 0.75, 1e-12);
  EXPECT_NEAR((m.nearest_line_point({-4.0, 1.2}) - Eigen::Vector2d(-4.0, 1.1)).norm(), 0, 1e-12);
  EXPECT_TRUE(m.on_carpet({5.1, 3.6}));
  EXPECT_FALSE(m.on_carpet({5.3, 0.0}));
}

}  // namespace
}  // namespace naoloop::field
