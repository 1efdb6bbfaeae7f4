// The SPL field drawn to scale: grass, lines, centre circle, penalty and goal areas, goals and
// marks, in the field frame (+x towards the opponent goal, to the right; +y up in the picture).
// The dimensions come from the caller (common/team/core/field_geometry.h); this library knows no team.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>

namespace naoloop::plot {

struct FieldDimensions {
  double length_m = 9.0, width_m = 6.0;
  double penalty_area_length_m = 1.65, penalty_area_width_m = 4.0;
  double goal_area_length_m = 0.6, goal_area_width_m = 2.2;
  double goal_width_m = 1.5;
  double centre_circle_diameter_m = 1.5;
  double penalty_mark_distance_m = 1.3;
  double border_strip_m = 0.7;
};

inline const cv::Scalar kGrass(60, 140, 40);
inline const cv::Scalar kFieldLine(255, 255, 255);

// Field metres to picture pixels, with `top_px` rows above the field (a title).
struct FieldFrame {
  FieldDimensions field;
  double px_per_m = 80.0;
  int top_px = 0;
  cv::Point px(double x_m, double y_m) const {
    return {
        static_cast<int>(std::lround((x_m + field.length_m / 2 + field.border_strip_m) * px_per_m)),
        top_px + static_cast<int>(std::lround((field.width_m / 2 + field.border_strip_m - y_m) * px_per_m))};
  }
  int len(double m) const { return static_cast<int>(std::lround(m * px_per_m)); }
  cv::Size size() const {
    return {len(field.length_m + 2 * field.border_strip_m),
            top_px + len(field.width_m + 2 * field.border_strip_m)};
  }
};

// A new picture of frame.size(): white above the field, the field drawn below.
cv::Mat draw_spl_field(const FieldFrame& frame);

}  // namespace naoloop::plot
