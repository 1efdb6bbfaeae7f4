// The field feature detector's parameters, each with its unit and why it has its value.
#pragma once

namespace naoloop::field_features {

struct ColourSettings {
  int sample_step_px = 8;    // the grid the carpet's brightness is estimated on
  int green_margin_dn = 10;  // green: G above both R and B by this much (8-bit DN)
  double white_share = 0.4;  // white: brighter than the carpet by this share of (250 - carpet)
  int white_min_contrast_dn = 30;
  double line_share = 0.2;       // a line pixel on a scanline: brighter by this share (partly covered)
  int white_max_chroma_dn = 60;  // white: max - min channel at most this (white balance jitter)
  double dark_share = 0.5;       // dark (the ball's patches): darker than this share of the carpet
};

struct LinePointSettings {
  int scan_step_px = 4;          // spacing of the vertical and the horizontal scanlines
  double max_range_m = 6.0;      // points farther away are not taken (a pixel there spans ~10 cm)
  double min_width_ratio = 0.3;  // a run's width against the line's expected 50 mm in pixels
  double max_width_ratio = 1.7;  // either scan direction crosses a line within 45 deg (1.41), a post is 2
  double slack_px = 2.0;         // blur widens a run by about this much
  int green_gap_px = 4;          // green must follow a run within this many pixels on both sides
};

struct LineFitSettings {
  double inlier_base_m = 0.03;  // inlier distance: base + per_m2 * range^2 (a pixel's footprint)
  double inlier_per_m2 = 0.006;
  double max_angle_rad = 0.3;  // a point's own direction against the line's
  int min_points = 4;
  double min_length_m = 0.3;
  double max_gap_m = 0.45;  // a segment is split at a larger gap between its points
  int max_segments = 12;
  double circle_min_span_rad = 1.0;  // an arc shorter than this is too like a straight line
  double circle_max_gap_rad = 0.35;  // the arc is the longest run of points without a wider gap
  int circle_min_points = 8;
  double circle_line_rms_m = 0.03;  // a set of points a line fits this well is no arc
};

struct IntersectionSettings {
  double max_cos = 0.35;          // the lines of an L, T or X are perpendicular: |cos| below this
  double end_tolerance_m = 0.3;   // an intersection this near a segment's end is at that end
  double middle_margin_m = 0.12;  // a line going on this far beyond it (past the 50 mm width) crosses it
  double open_margin_px = 10.0;   // a segment ending this near the image border may go on beyond it
  double arm_m = 0.25;            // the orientation's second point, this far along it
};

struct BlobSettings {
  int min_pixels = 12;
  double mark_min_m = 0.06;  // a penalty mark's ground extent (100 mm, its image shortened)
  double mark_max_m = 0.2;
  double mark_max_range_m = 4.0;  // farther, a broken far line's dashes look alike
  double ball_radius_m = 0.05;
  double ball_min_cover = 0.8;        // of its image disc, not green (blur greys patches and rim)
  double ball_min_dark_share = 0.02;  // a football's pentagons are ~28 % of it; blur greys them
  double ball_min_white_share = 0.3;
  double ball_min_ring_green = 0.35;  // around it: carpet, a line or two crossing
  double post_radius_m = 0.05;
  double post_min_width_m = 0.06;  // a line seen along its length is 0.05 m wide
  double post_max_width_m = 0.2;
  double post_min_visible_height_m = 0.3;  // of post seen above its foot (or up to the image top)
};

struct DetectorSettings {
  ColourSettings colour;
  LinePointSettings line_points;
  LineFitSettings line_fit;
  IntersectionSettings intersections;
  BlobSettings blobs;
  double orientation_stddev_rad = 0.1;  // what an intersection's orientation claims
};

}  // namespace naoloop::field_features
