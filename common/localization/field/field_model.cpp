#include "localization/field/field_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "localization/field/field_pose.h"

namespace naoloop::field {

const char* feature_name(FeatureType type) {
  switch (type) {
    case FeatureType::kLine:
      return "line";
    case FeatureType::kLCorner:
      return "L";
    case FeatureType::kTJunction:
      return "T";
    case FeatureType::kXCross:
      return "X";
    case FeatureType::kCentreCircle:
      return "centre_circle";
    case FeatureType::kPenaltyMark:
      return "penalty_mark";
    case FeatureType::kGoalPost:
      return "goal_post";
  }
  return "line";
}

bool has_orientation(FeatureType type) {
  return type == FeatureType::kLCorner || type == FeatureType::kTJunction || type == FeatureType::kXCross;
}

double orientation_period_rad(FeatureType type) { return type == FeatureType::kXCross ? kPi / 2 : 2 * kPi; }

Eigen::Vector2d LineSegment::nearest_point(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2d d = end_m - start_m;
  const double length2 = d.squaredNorm();
  if (length2 <= 0.0) return start_m;
  const double t = std::clamp((p_m - start_m).dot(d) / length2, 0.0, 1.0);
  return start_m + t * d;
}

FieldModel::FieldModel(const FieldDimensions& dimensions)
    : dimensions_(dimensions), by_type_(kFeatureTypeCount) {
  const double hx = dimensions.half_length_m();
  const double hy = dimensions.half_width_m();
  const auto segment = [&](double x0, double y0, double x1, double y1) {
    segments_.push_back({Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)});
  };
  segment(-hx, -hy, -hx, hy);  // own goal line
  segment(hx, -hy, hx, hy);    // opponent goal line
  segment(-hx, hy, hx, hy);    // left side line
  segment(-hx, -hy, hx, -hy);  // right side line
  segment(0.0, -hy, 0.0, hy);  // halfway line

  // Corners: the bisector points into the field.
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      add_point(FeatureType::kLCorner, sx * hx, sy * hy, std::atan2(-sy, -sx));
    }
  }
  // The halfway line ends on the side lines: its stem points into the field.
  for (const double sy : {-1.0, 1.0}) add_point(FeatureType::kTJunction, 0.0, sy * hy, std::atan2(-sy, 0.0));
  // It crosses the centre circle.
  for (const double sy : {-1.0, 1.0})
    add_point(FeatureType::kXCross, 0.0, sy * centre_circle_radius_m(), 0.0);
  add_point(FeatureType::kCentreCircle, 0.0, 0.0, 0.0);

  // Per half (sx = -1 own, +1 opponent): penalty area, goal area, penalty mark, goal posts.
  for (const double sx : {-1.0, 1.0}) {
    const double inward = std::atan2(0.0, -sx);  // from the goal line towards the centre
    const auto box = [&](double length_m, double width_m) {
      const double front_x = sx * (hx - length_m);
      const double half_w = width_m / 2;
      segment(front_x, -half_w, front_x, half_w);   // front line
      segment(sx * hx, half_w, front_x, half_w);    // left side
      segment(sx * hx, -half_w, front_x, -half_w);  // right side
      for (const double sy : {-1.0, 1.0}) {
        // The box's side meets the goal line: the side is the stem.
        add_point(FeatureType::kTJunction, sx * hx, sy * half_w, inward);
        // Its front corners: the bisector points back to the goal line and to the box's middle.
        add_point(FeatureType::kLCorner, front_x, sy * half_w, std::atan2(-sy, sx));
      }
    };
    box(dimensions.penalty_area_length_m, dimensions.penalty_area_width_m);
    box(dimensions.goal_area_length_m, dimensions.goal_area_width_m);
    add_point(FeatureType::kPenaltyMark, sx * (hx - dimensions.penalty_mark_distance_m), 0.0, 0.0);
    for (const double sy : {-1.0, 1.0}) {
      add_point(FeatureType::kGoalPost, sx * hx, sy * dimensions.goal_post_distance_m / 2, 0.0);
    }
  }
}

void FieldModel::add_point(FeatureType type, double x_m, double y_m, double orientation_rad) {
  FieldPoint p{type, Eigen::Vector2d(x_m, y_m), orientation_rad};
  points_.push_back(p);
  by_type_[static_cast<int>(type)].push_back(p);
}

const std::vector<FieldPoint>& FieldModel::points_of(FeatureType type) const {
  return by_type_[static_cast<int>(type)];
}

Eigen::Vector2d FieldModel::nearest_line_point(const Eigen::Vector2d& p_m) const {
  Eigen::Vector2d best = p_m;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const LineSegment& s : segments_) {
    const Eigen::Vector2d q = s.nearest_point(p_m);
    const double d2 = (q - p_m).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  const double r = p_m.norm();
  if (r > 1e-9) {
    const Eigen::Vector2d q = p_m * (centre_circle_radius_m() / r);
    if ((q - p_m).squaredNorm() < best_d2) best = q;
  }
  return best;
}

bool FieldModel::on_carpet(const Eigen::Vector2d& p_m) const {
  return std::abs(p_m.x()) <= dimensions_.half_length_m() + dimensions_.border_strip_m &&
         std::abs(p_m.y()) <= dimensions_.half_width_m() + dimensions_.border_strip_m;
}

}  // namespace naoloop::field
