// OpenCV views of the board model (camera/checkerboard.h: the board, its frame, cell coordinates,
// corner ids and its loader, written down there once) and the detector's pattern-size flag.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibration/camera/checkerboard.h"

namespace naoloop::vision {

using camera::Checkerboard;
using camera::PatternSize;
using camera::Rgb;

// Parses "COLSxROWS" (e.g. "3x3", "9x6"); both at least 2 and at most 64.
// Throws std::invalid_argument naming the problem.
PatternSize parse_pattern_size(const std::string& text);

// Inner corners in the feet frame, metres, z = 0, in corner-id order.
std::vector<cv::Point3d> inner_corners_m(const Checkerboard& board);
// Cell coordinates (a, b) -> feet frame (metres, z = 0), and back.
cv::Point3d cell_to_feet_m(const Checkerboard& board, double a, double b);
cv::Point2d feet_to_cell(const Checkerboard& board, double x_m, double y_m);

}  // namespace naoloop::vision
