// The calibration marker: a checkerboard lying flat on the ground in front of the feet
// (format: config/markers/default_board.yaml).
//
// Frame: the feet frame F (origin on the ground midway between the feet, x forward, y left, z up).
// Inner corners have ids row by row: row 0 is farthest from the robot (largest x), and in a row ids
// run from the robot's left (+y) to its right (-y); for the default board id 0 = (0.7, 0.1),
// id 1 = (0.7, 0.0), ..., id 8 = (0.5, -0.1) m. Rows and columns are those of the board before its
// yaw rotation about its centre.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace naoloop::camera {

struct Checkerboard {
  int squares_x = 4;  // squares along the feet frame's x axis
  int squares_y = 4;
  double square_size_m = 0.1;
  Eigen::Vector3d center_in_feet_m{0.6, 0.0, 0.0};
  double yaw_rad = 0.0;
  std::array<int, 3> colour_a_rgb{245, 130, 20};  // the far-left square
  std::array<int, 3> colour_b_rgb{30, 70, 200};
  std::array<int, 3> carpet_rgb{40, 140, 50};

  int inner_rows() const { return squares_x - 1; }  // along x
  int inner_cols() const { return squares_y - 1; }  // along y
  int num_corners() const { return inner_rows() * inner_cols(); }
  // Position of an inner corner in the feet frame (m); throws std::out_of_range for a bad id.
  Eigen::Vector3d corner_in_feet(int id) const;
  std::vector<Eigen::Vector3d> corners_in_feet() const;
};

// Throws std::invalid_argument naming the file and the bad field.
Checkerboard load_checkerboard(const std::string& path);
// config/markers/default_board.yaml.
Checkerboard load_default_checkerboard();

}  // namespace naoloop::camera
