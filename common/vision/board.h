// The calibration marker: a checkerboard lying flat on the ground (config/markers/*.yaml).
//
// Frames and units, written down once for the whole vision library:
//   marker frame  the feet frame of the board file: origin on the ground midway between the feet,
//                 x forward, y to the robot's left, z up. The board lies in its z = 0 plane.
//                 The vision library works in metres in this frame ("board frame" below means it).
//   cell coords   (a, b) in square units on the board: a runs from the far edge (largest x) towards
//                 the robot, b from the left edge (largest y) to the right. Square (ia, ib) covers
//                 [ia, ia+1) x [ib, ib+1); inner corner (row r, column c) sits at (a, b) = (r+1, c+1).
//   corner ids    row by row: id = r * corner_cols + c; row 0 is the far row, columns run from the
//                 robot's left to its right (as in default_board.yaml).
// Square (ia, ib) has colour_a when ia + ib is even (the far-left square is colour_a).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace naoloop::vision {

// An 8-bit sRGB colour as written in the config files (0..255 per channel).
struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

// Inner-corner grid of a checkerboard: `cols` corners per row, `rows` rows.
struct PatternSize {
  int cols = 3;
  int rows = 3;
  int count() const { return cols * rows; }
  bool operator==(const PatternSize& o) const { return cols == o.cols && rows == o.rows; }
  bool operator!=(const PatternSize& o) const { return !(*this == o); }
};

// Parses "COLSxROWS" (e.g. "3x3", "9x6"); both at least 2 and at most 64.
// Throws std::invalid_argument naming the problem.
PatternSize parse_pattern_size(const std::string& text);

struct BoardDefinition {
  int squares_x = 4;  // squares along the marker frame's x axis
  int squares_y = 4;  // squares along the marker frame's y axis
  double square_size_mm = 100.0;
  double center_x_mm = 600.0;  // board centre in the marker frame
  double center_y_mm = 0.0;
  double yaw_deg = 0.0;        // rotation of the board about z
  Rgb colour_a{245, 130, 20};  // orange: the far-left square
  Rgb colour_b{30, 70, 200};   // blue
  Rgb carpet{40, 140, 50};     // field-green carpet around the board

  // Inner corners: corner_cols() per row (along y), corner_rows() rows (along x).
  PatternSize pattern() const { return {squares_y - 1, squares_x - 1}; }

  // Inner corners in the marker frame, metres, z = 0, in corner-id order.
  std::vector<cv::Point3d> inner_corners_m() const;

  // Cell coordinates (a, b) -> marker frame (metres, z = 0), and back.
  cv::Point3d cell_to_marker_m(double a, double b) const;
  cv::Point2d marker_to_cell(double x_m, double y_m) const;

  // Colour of square (ia, ib); ia in [0, squares_x), ib in [0, squares_y).
  const Rgb& square_colour(int ia, int ib) const { return ((ia + ib) % 2 == 0) ? colour_a : colour_b; }

  // Throws std::invalid_argument when a field is out of range.
  void validate() const;
};

// Reads a board file (format of config/markers/default_board.yaml). The optional field
// `style: black_white` replaces colour_a / colour_b with black / white.
// Throws std::runtime_error naming the file and the field on any problem.
BoardDefinition load_board_yaml(const std::string& path);

// The project's default board file (config/markers/default_board.yaml).
std::string default_board_path();

}  // namespace naoloop::vision
