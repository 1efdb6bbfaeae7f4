// The project's one board model: the calibration marker, a checkerboard lying flat on the ground in
// front of the feet, and its one loader (format: config/markers/default_board.yaml).
//
// Frame (the one frame of the marker, for every library): the feet frame F, origin on the ground
// midway between the feet, x forward, y to the robot's left, z up. The board lies in its z = 0 plane.
// Cell coordinates (a, b) are in square units on the board before its yaw rotation about its centre:
// a runs from the far edge (largest x) towards the robot, b from the left edge (largest y) to the
// right. Square (ia, ib) covers [ia, ia+1) x [ib, ib+1); inner corner (row r, column c) sits at
// (a, b) = (r+1, c+1). Inner corners have ids row by row, id = r * corner columns + c: row 0 is
// farthest from the robot, and in a row ids run from the robot's left (+y) to its right (-y); for the
// default board id 0 = (0.7, 0.1), id 1 = (0.7, 0.0), ..., id 8 = (0.5, -0.1) m.
// Square (ia, ib) has colour_a when ia + ib is even (the far-left square is colour_a).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace naoloop::camera {

// The bounds of a board file: squares each way, and the square size (a 65 x 65 board of 2 m squares
// is 130 m wide; any more is not a marker).
constexpr int kMinBoardSquares = 3;
constexpr int kMaxBoardSquares = 65;
constexpr double kMaxSquareSizeMm = 2000.0;
constexpr double kMaxBoardCentreMm = 10000.0;  // |centre x|, |centre y| in the feet frame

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

struct Checkerboard {
  int squares_x = 4;  // squares along the feet frame's x axis
  int squares_y = 4;  // squares along its y axis
  double square_size_m = 0.1;
  Eigen::Vector3d center_in_feet_m{0.6, 0.0, 0.0};  // z = 0: on the ground
  double yaw_rad = 0.0;                             // rotation of the board about z
  Rgb colour_a{245, 130, 20};                       // orange: the far-left square
  Rgb colour_b{30, 70, 200};                        // blue
  Rgb carpet{40, 140, 50};                          // field-green carpet around the board

  int inner_rows() const { return squares_x - 1; }  // along x
  int inner_cols() const { return squares_y - 1; }  // along y
  int num_corners() const { return inner_rows() * inner_cols(); }
  PatternSize pattern() const { return {inner_cols(), inner_rows()}; }

  // Position of an inner corner in the feet frame (m); throws std::out_of_range for a bad id.
  Eigen::Vector3d corner_in_feet(int id) const;
  std::vector<Eigen::Vector3d> corners_in_feet() const;

  // Cell coordinates (a, b) -> feet frame (metres, z = 0), and back.
  Eigen::Vector3d cell_to_feet(double a, double b) const;
  Eigen::Vector2d feet_to_cell(double x_m, double y_m) const;

  // Colour of square (ia, ib); ia in [0, squares_x), ib in [0, squares_y).
  const Rgb& square_colour(int ia, int ib) const { return ((ia + ib) % 2 == 0) ? colour_a : colour_b; }

  // Throws std::invalid_argument when a field is out of the bounds above.
  void validate() const;
};

// Reads a board file: squares_x, squares_y (kMinBoardSquares..kMaxBoardSquares), square_size_mm
// (0..kMaxSquareSizeMm], center_x_mm, center_y_mm, optional yaw_deg, colour_a_rgb, colour_b_rgb,
// carpet_rgb, and `style`: colour (default) or black_white (colour_a black, colour_b white).
// Throws util::InputError naming the file and the field (unknown keys, wrong types, values out of range).
Checkerboard load_checkerboard(const std::string& path);
// config/markers/default_board.yaml.
std::string default_board_path();
Checkerboard load_default_checkerboard();

}  // namespace naoloop::camera
