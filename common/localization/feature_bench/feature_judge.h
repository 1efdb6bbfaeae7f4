// The judge of the field feature detector: a frame's detections (robot frame) against the renderer's
// truth (field frame), mapped through the robot's true pose. Only the benchmark reads the truth.
//
// Point features (L, T, X, centre circle, penalty mark, goal post, ball): each true feature of a
// type in sight and within max_point_range_m of the robot takes the nearest unmatched detection of
// that type within match_radius_m (in the order of the truth); a detection left over is a false
// positive (a T reported as an L is a false L and a missed T), unless it lies within match_radius_m
// of a true feature of its type in sight beyond the range: that one is not judged (not counted). Lines: a
// line percept is true when it lies within line_tolerance_m of a field line (the centre circle included),
// else a false positive; a true line point in sight within max_line_range_m is detected when a line percept
// lies within line_coverage_m of it. Errors: the distance between a matched detection and its truth on the
// ground (a line percept's: to the nearest field line point); NEES: e^T Sigma^-1 e of the matched detections,
// whose mean is 2 for a covariance that states its error.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "localization/field/field_model.h"
#include "localization/field/field_pose.h"
#include "localization/field_features/field_feature_detector.h"
#include "localization/field_render/field_truth.h"

namespace naoloop::feature_bench {

struct JudgeSettings {
  double match_radius_m = 0.5;
  double max_point_range_m = 5.0;
  double max_line_range_m = 5.0;
  double line_tolerance_m = 0.15;
  double line_coverage_m = 0.25;
};

// Types judged: the field's seven and the ball.
inline constexpr int kJudgedTypes = field::kFeatureTypeCount + 1;
inline constexpr int kBallIndex = field::kFeatureTypeCount;
std::string judged_type_name(int index);  // feature_name(), "ball"

struct TypeFigures {
  int truths = 0;           // in sight and in range
  int detected = 0;         // of them, matched
  int detections = 0;       // reported
  int false_positives = 0;  // reported and not matched
  std::vector<double> errors_m;
  std::vector<double> nees;
};

struct JudgeFigures {
  std::array<TypeFigures, kJudgedTypes> types;
  int frames = 0;
};

class FeatureJudge {
 public:
  FeatureJudge(const field::FieldModel& field, const JudgeSettings& settings);
  // One camera frame: its truth, what was detected, the robot's true pose.
  void add_frame(const field_render::FieldTruth& truth, const field_features::FeatureDetection& detection,
                 const field::FieldPose& true_pose, JudgeFigures* figures) const;

 private:
  void judge_lines(const field_render::FieldTruth& truth, const field_features::FeatureDetection& detection,
                   const field::FieldPose& pose, TypeFigures* figures) const;

  const field::FieldModel& field_;
  JudgeSettings settings_;
};

// Nearest-rank percentile q in [0, 1]; 0 for no values.
double percentile(std::vector<double> values, double q);

}  // namespace naoloop::feature_bench
