// L, T and X intersections of the ground segments (line_fitting.h), robot frame.
//
// Two segments at right angles (|cos| < max_cos) meet where their lines do, P. On each, P is in the
// middle when the segment goes on at least middle_margin_m beyond it on both sides, else at the
// nearer end when within end_tolerance_m of the segment, else the pair does not meet.
// An end the line may go on beyond (open: out of the image or range) could be a middle: such a pair
// is left out rather than guessed.
//   end + end      L, oriented along the bisector of the two arms (P towards the far ends)
//   end + middle   T, oriented along the stem (the segment that ends), away from the bar
// The field's lines meet at right angles, and a long segment's direction is better known than a
// short one's: the corner is placed where the midpoint of the shorter arm (of an L; the stem of a T)
// falls on the longer arm's (the bar's) line, and that arm's direction is taken as the other's normal.
//   middle+middle  nothing (no two straight lines of the field cross)
// X: a segment through the centre circle's centre (within end_tolerance_m / 2) crosses the circle at
// c +- R u (u its direction) where that point is inside the segment; oriented along u.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "localization/field/field_model.h"
#include "localization/field_features/detector_settings.h"
#include "localization/field_features/line_fitting.h"

namespace naoloop::field_features {

struct GroundIntersection {
  field::FeatureType type = field::FeatureType::kLCorner;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // robot frame
  double orientation_rad = 0.0;                          // robot frame (field/README.md)
};

std::vector<GroundIntersection> find_intersections(const FieldLines& lines, double circle_radius_m,
                                                   const IntersectionSettings& settings);

}  // namespace naoloop::field_features
