// The field's objects that are not lines, found in the colour classes (colour_classes.h) with the
// believed camera (robot frame).
//
// Penalty marks: the connected regions of white or dark pixels below the horizon row that are within
//   mark_max_range_m, have no dark pixels, a ground extent (across and along the view, through the
//   box's middle row and column) between mark_min_m and mark_max_m, do not touch the border, have
//   green around them (three quarters of a ring as wide as the box: a broken far line's dashes have
//   neighbours there) and nothing as bright as a line on their row for twice their width either
//   side; the mark's point is the region's centroid.
// The ball: ball.h.
// Goal posts: columns whose longest vertical white run stands up from the ground to at least
//   post_min_visible_height_m above its bottom (the height of the run's top on the vertical line
//   above the foot), or to the image top; neighbouring such columns form a post when most of them
//   reach down to about the lowest one's bottom (the foot: a post leaning in the image ends higher
//   on its outer columns, a slanted line on most), its ground width at the foot is a post's (and
//   half way up no wider, at the foot's metres per pixel: a robot's round foot is not), and most
//   foot columns are still white 60 % of the way up (a line running away from the camera narrows
//   with distance). The post's centre is its radius beyond the foot, away from the camera.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "localization/field_features/colour_classes.h"
#include "localization/field_features/detector_settings.h"
#include "localization/percepts/ground_camera.h"

namespace naoloop::field_features {

struct GroundBlob {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();     // the pixel the percept is made from
  Eigen::Vector2d ground_m = Eigen::Vector2d::Zero();  // robot frame
  double radius_px = 0.0;                              // the ball's image radius (ball only)
};

struct Blobs {
  std::vector<GroundBlob> penalty_marks;
  std::vector<GroundBlob> balls;  // the ball's centre above ground_m; uv_px the pixel of ground_m
  std::vector<GroundBlob> posts;  // ground_m the post's centre; uv_px its pixel (or the foot's)
};

Blobs find_blobs(const ColourImage& colours, const percepts::GroundCamera& camera, int first_row,
                 const BlobSettings& settings);

}  // namespace naoloop::field_features
