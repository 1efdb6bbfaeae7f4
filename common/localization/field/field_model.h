// The field as the localization sees it: what a camera can find on it, in the field frame
// (README.md of this folder), built once from the dimensions.
//
//   segments        the 17 straight lines (2 goal lines, 2 side lines, the halfway line, per half
//                   the 3 lines of the penalty area and the 3 of the goal area), between line centres
//   points          every point feature with its type: 12 L (4 field corners, 4 penalty-area and 4
//                   goal-area corners), 10 T (halfway line on the side lines; penalty- and goal-area
//                   lines on the goal lines), 2 X (halfway line across the centre circle), the centre
//                   circle's centre, 2 penalty marks, 4 goal posts (centres, on the goal lines)
// Orientations of L, T and X: README.md of this folder.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "localization/field/field_dimensions.h"

namespace naoloop::field {

enum class FeatureType { kLine, kLCorner, kTJunction, kXCross, kCentreCircle, kPenaltyMark, kGoalPost };
inline constexpr int kFeatureTypeCount = 7;

// "line", "L", "T", "X", "centre_circle", "penalty_mark", "goal_post".
const char* feature_name(FeatureType type);
// True for the intersections, whose orientation is part of the feature.
bool has_orientation(FeatureType type);
// The angle an intersection's orientation is defined modulo: 2 pi for L and T, pi/2 for X.
double orientation_period_rad(FeatureType type);

struct LineSegment {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_m = Eigen::Vector2d::Zero();

  double length_m() const { return (end_m - start_m).norm(); }
  // The point of the segment nearest `p_m`.
  Eigen::Vector2d nearest_point(const Eigen::Vector2d& p_m) const;
};

struct FieldPoint {
  FeatureType type = FeatureType::kPenaltyMark;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double orientation_rad = 0.0;  // L, T and X only (README.md); 0 otherwise
};

class FieldModel {
 public:
  explicit FieldModel(const FieldDimensions& dimensions);

  const FieldDimensions& dimensions() const { return dimensions_; }
  const std::vector<LineSegment>& segments() const { return segments_; }
  const std::vector<FieldPoint>& points() const { return points_; }
  // The point features of one type (not kLine).
  const std::vector<FieldPoint>& points_of(FeatureType type) const;
  Eigen::Vector2d centre_circle_centre_m() const { return Eigen::Vector2d::Zero(); }
  double centre_circle_radius_m() const { return dimensions_.centre_circle_diameter_m / 2; }

  // The nearest line point to `p_m` over every segment and the centre circle (lines only).
  Eigen::Vector2d nearest_line_point(const Eigen::Vector2d& p_m) const;
  // True when `p_m` is inside the carpet (the lines plus the border strip).
  bool on_carpet(const Eigen::Vector2d& p_m) const;

 private:
  void add_point(FeatureType type, double x_m, double y_m, double orientation_rad);

  FieldDimensions dimensions_;
  std::vector<LineSegment> segments_;
  std::vector<FieldPoint> points_;
  std::vector<std::vector<FieldPoint>> by_type_;
};

}  // namespace naoloop::field
