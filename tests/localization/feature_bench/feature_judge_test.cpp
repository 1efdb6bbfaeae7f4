// The feature benchmark's judge: matches by type within the radius, counts what is left over as
// false, a T reported as an L is a false L and a missed T, line percepts judged by their distance
// to the field's lines.
#include "localization/feature_bench/feature_judge.h"

#include <gtest/gtest.h>

namespace naoloop::feature_bench {
namespace {

const field::FieldModel& spl() {
  static const field::FieldModel model{field::FieldDimensions{}};
  return model;
}

field_features::DetectedFeature detected(field::FeatureType type, double x_m, double y_m) {
  field_features::DetectedFeature d;
  d.percept.type = type;
  d.percept.position_m = {x_m, y_m};
  d.percept.covariance_m2 = 0.01 * Eigen::Matrix2d::Identity();  // 10 cm
  return d;
}

const TypeFigures& of(const JudgeFigures& f, field::FeatureType type) {
  return f.types[static_cast<std::size_t>(type)];
}

TEST(FeatureJudge, MatchesByTypeWithinTheRadiusThroughTheTruePose) {
  const FeatureJudge judge(spl(), JudgeSettings{});
  const field::FieldPose pose{-2.0, 0.0, field::kPi};  // facing the own goal: robot x = -field x
  field_render::FieldTruth truth;
  truth.points.push_back({field::FeatureType::kPenaltyMark, {-3.2, 0.0}, {320, 300}, 0.0});
  truth.points.push_back({field::FeatureType::kTJunction, {-4.5, 1.1}, {500, 200}, 0.0});
  field_features::FeatureDetection d;
  d.features.push_back(detected(field::FeatureType::kPenaltyMark, 1.25, 0.0));  // 5 cm off
  d.features.push_back(detected(field::FeatureType::kLCorner, 2.5, -1.1));      // the T, called an L
  JudgeFigures f;
  judge.add_frame(truth, d, pose, &f);
  EXPECT_EQ(f.frames, 1);
  EXPECT_EQ(of(f, field::FeatureType::kPenaltyMark).detected, 1);
  EXPECT_EQ(of(f, field::FeatureType::kPenaltyMark).false_positives, 0);
  ASSERT_EQ(of(f, field::FeatureType::kPenaltyMark).errors_m.size(), 1u);
  EXPECT_NEAR(of(f, field::FeatureType::kPenaltyMark).errors_m[0], 0.05, 1e-9);
  EXPECT_NEAR(of(f, field::FeatureType::kPenaltyMark).nees[0], 0.25, 1e-9);  // (5 cm / 10 cm)^2
  EXPECT_EQ(of(f, field::FeatureType::kTJunction).truths, 1);
  EXPECT_EQ(of(f, field::FeatureType::kTJunction).detected, 0);
  EXPECT_EQ(of(f, field::FeatureType::kLCorner).false_positives, 1);
}

TEST(FeatureJudge, ADetectionOfAFeatureBeyondTheRangeIsNotJudged) {
  JudgeSettings settings;
  settings.max_point_range_m = 2.0;
  const FeatureJudge judge(spl(), settings);
  const field::FieldPose pose{-1.0, 0.0, field::kPi};
  field_render::FieldTruth truth;
  truth.points.push_back({field::FeatureType::kPenaltyMark, {-3.2, 0.0}, {320, 300}, 0.0});  // 2.2 m away
  field_features::FeatureDetection d;
  d.features.push_back(detected(field::FeatureType::kPenaltyMark, 2.25, 0.0));  // that mark
  d.features.push_back(detected(field::FeatureType::kPenaltyMark, 1.0, 1.0));   // nothing there
  JudgeFigures f;
  judge.add_frame(truth, d, pose, &f);
  EXPECT_EQ(of(f, field::FeatureType::kPenaltyMark).truths, 0);
  EXPECT_EQ(of(f, field::FeatureType::kPenaltyMark).detections, 1);
  EXPECT_EQ(of(f, field::FeatureType::kPenaltyMark).false_positives, 1);
}

TEST(FeatureJudge, LinePerceptsAreJudgedByTheirDistanceToTheFieldsLines) {
  const FeatureJudge judge(spl(), JudgeSettings{});
  const field::FieldPose pose{0.0, 0.0, 0.0};
  field_render::FieldTruth truth;
  truth.line_points.push_back({field::FeatureType::kLine, {1.0, 3.0}, {0, 0}, 0.0});
  truth.line_points.push_back({field::FeatureType::kLine, {2.0, 3.0}, {0, 0}, 0.0});
  field_features::FeatureDetection d;
  d.features.push_back(detected(field::FeatureType::kLine, 1.1, 2.98));  // on the side line
  d.features.push_back(detected(field::FeatureType::kLine, 2.0, 2.0));   // on nothing
  JudgeFigures f;
  judge.add_frame(truth, d, pose, &f);
  const TypeFigures& lines = of(f, field::FeatureType::kLine);
  EXPECT_EQ(lines.detections, 2);
  EXPECT_EQ(lines.false_positives, 1);
  EXPECT_EQ(lines.truths, 2);
  EXPECT_EQ(lines.detected, 1);  // the point 1 m on is not covered
  ASSERT_EQ(lines.errors_m.size(), 1u);
  EXPECT_NEAR(lines.errors_m[0], 0.02, 1e-9);
}

TEST(FeatureJudge, PercentilesAreNearestRank) {
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  EXPECT_EQ(percentile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_EQ(percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.95), 10.0);
}

}  // namespace
}  // namespace naoloop::feature_bench
