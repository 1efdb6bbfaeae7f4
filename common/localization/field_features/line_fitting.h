// Field lines on the ground from their points (line_points.h): the centre circle first, then the
// straight segments, all in the robot frame.
//
// Circle (its radius R is the field's): each point with its direction proposes the two centres
// p +- R n (n normal to its direction); a point is an inlier of centre c when | |p - c| - R | is
// below its tolerance (inlier_base_m + inlier_per_m2 range^2) and its direction is within
// max_angle_rad of the circle's tangent. The best centre is refined by Gauss-Newton on
// sum (|p - c| - R)^2 and taken when it has circle_min_points, spans circle_min_span_rad of arc without a gap
// above circle_max_gap_rad and its points are not a straight line (their RMS distance to their own line above
// circle_line_rms_m). Lines: among the points left, each proposes the line through it along its direction;
// the one with the most inliers (distance and direction as above) is refitted (principal axis of its
// inliers), split at gaps above max_gap_m, and its pieces of min_points and min_length_m are segments; its
// inliers leave the pool; again, up to max_segments. Every proposal is tried (no random sampling), so
// one image gives one result.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "localization/field_features/detector_settings.h"
#include "localization/field_features/line_points.h"

namespace naoloop::field_features {

struct GroundSegment {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();  // robot frame
  Eigen::Vector2d end_m = Eigen::Vector2d::Zero();
  int points = 0;
  bool start_open = false;  // the line may go on beyond this end, out of the image or out of range
  bool end_open = false;

  double length_m() const { return (end_m - start_m).norm(); }
  Eigen::Vector2d direction() const { return (end_m - start_m).normalized(); }
};

struct GroundCircle {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();  // robot frame
  int points = 0;
  double span_rad = 0.0;
};

struct FieldLines {
  std::vector<GroundSegment> segments;
  std::optional<GroundCircle> circle;
};

// A segment's end is open when the line may go on beyond it: the ground 15 cm beyond is out of range
// or within open_margin_px of the image border, or the image is still white (`classes`,
// colour_classes.h) at two of the points 12, 22 and 32 cm beyond it.
FieldLines fit_field_lines(const std::vector<LinePoint>& points, double circle_radius_m,
                           const percepts::GroundCamera& camera, const cv::Mat& classes,
                           double open_margin_px, double max_range_m, const LineFitSettings& settings);

}  // namespace naoloop::field_features
