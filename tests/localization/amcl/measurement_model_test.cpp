// The measurement model: the true pose explains the percepts best, an outlier costs no more than the
// gate, a line percept says nothing about where along the line it lies, bad percepts are refused.
#include "localization/amcl/measurement_model.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoloop::amcl {
namespace {

using field::FeatureType;

percepts::Percept point(FeatureType type, const field::FieldPose& pose, const Eigen::Vector2d& field_m,
                        double orientation_field_rad = 0.0) {
  percepts::Percept p;
  p.type = type;
  p.position_m = pose.to_robot(field_m);
  p.covariance_m2 = 0.05 * 0.05 * Eigen::Matrix2d::Identity();
  if (field::has_orientation(type)) {
    p.orientation_rad = field::wrap_angle_rad(orientation_field_rad - pose.theta_rad);
    p.orientation_stddev_rad = 0.1;
  }
  return p;
}

class MeasurementModelTest : public ::testing::Test {
 protected:
  field::FieldModel field{field::FieldDimensions{}};
  AssociationGrid grid{field};
  MeasurementModel model{grid, 3.0, 1.0};
};

TEST_F(MeasurementModelTest, TheTruePoseExplainsThePerceptsBest) {
  const field::FieldPose truth{-2.0, -1.0, 0.3};
  const std::vector<PreparedPercept> p =
      prepare({point(FeatureType::kPenaltyMark, truth, {-3.2, 0.0}),
               point(FeatureType::kLCorner, truth, {-2.85, -2.0}, 3 * field::kPi / 4),
               point(FeatureType::kLine, truth, {-1.0, -3.0})});
  const double at_truth = model.gated_sum(truth, p);
  EXPECT_NEAR(at_truth, 0.0, 1e-9);
  for (const field::FieldPose& other : {field::FieldPose{-1.9, -1.0, 0.3}, field::FieldPose{-2.0, -0.9, 0.3},
                                        field::FieldPose{-2.0, -1.0, 0.35}}) {
    EXPECT_GT(model.gated_sum(other, p), at_truth + 1.0);
  }
  EXPECT_DOUBLE_EQ(model.fit(at_truth, p.size()), 1.0);
}

TEST_F(MeasurementModelTest, AnOutlierCostsNoMoreThanTheGate) {
  const field::FieldPose truth{0.0, 0.0, 0.0};
  const std::vector<PreparedPercept> p = prepare({point(FeatureType::kPenaltyMark, truth, {0.0, 1.5})});
  EXPECT_NEAR(model.gated_sum(truth, p), 9.0, 1e-12);
  EXPECT_NEAR(model.fit(9.0, 1), std::exp(-4.5), 1e-12);
  EXPECT_NEAR(model.log_likelihood(9.0), -4.5, 1e-12);
}

TEST_F(MeasurementModelTest, ALinePointSaysNothingAboutWhereAlongTheLine) {
  const field::FieldPose truth{1.0, 2.0, 0.0};
  const std::vector<PreparedPercept> p = prepare({point(FeatureType::kLine, truth, {1.0, 3.0})});
  EXPECT_NEAR(model.gated_sum({1.3, 2.0, 0.0}, p), 0.0, 1e-9);   // along the side line
  EXPECT_NEAR(model.gated_sum({1.0, 2.05, 0.0}, p), 1.0, 1e-9);  // 1 sigma across it
}

TEST_F(MeasurementModelTest, AnXIsTheSameUnderQuarterTurns) {
  const field::FieldPose truth{0.5, 0.2, 0.0};
  std::vector<PreparedPercept> p = prepare({point(FeatureType::kXCross, truth, {0.0, 0.75}, field::kPi / 2)});
  EXPECT_NEAR(model.gated_sum(truth, p), 0.0, 1e-9);
}

TEST_F(MeasurementModelTest, ABadPerceptIsRefused) {
  percepts::Percept bad = point(FeatureType::kPenaltyMark, {}, {-3.2, 0.0});
  bad.covariance_m2 << 1.0, 0.0, 0.0, -1.0;
  EXPECT_THROW(prepare({bad}), std::invalid_argument);
  bad = point(FeatureType::kPenaltyMark, {}, {-3.2, 0.0});
  bad.position_m.x() = std::nan("");
  EXPECT_THROW(prepare({bad}), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::amcl
