// Points of field lines in an image: white runs between green along vertical and horizontal
// scanlines, each placed on the ground through the believed camera with the line's direction there.
//
// A run of bright pixels [a, b] on a scanline (luma above the line threshold, not green:
// colour_classes.h) is a line's cross-section when green follows it within
// green_gap_px on both sides and its width is what a 50 mm line's is there (between min_width_ratio
// and max_width_ratio of 0.05 m over the ground length of one pixel at the run's centre, plus
// slack_px). Its point is the run's centre; its direction the image tangent of the edges (the luma
// gradients at both ends, Sobel) mapped to the ground: ground(c + 2 t) - ground(c - 2 t).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "localization/field_features/colour_classes.h"
#include "localization/field_features/detector_settings.h"
#include "localization/percepts/ground_camera.h"

namespace naoloop::field_features {

struct LinePoint {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d ground_m = Eigen::Vector2d::Zero();    // robot frame
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit, on the ground (sign arbitrary)
  double range_m = 0.0;
};

// The first image row whose pixels see the ground within `max_range_m` somewhere across the image
// (the horizon's row, from the believed camera); the image height when none does.
int first_ground_row(const percepts::GroundCamera& camera, double max_range_m);

std::vector<LinePoint> find_line_points(const ColourImage& colours, const percepts::GroundCamera& camera,
                                        int first_row, const LinePointSettings& settings);

}  // namespace naoloop::field_features
