#include "calibration/vision/board.h"

#include <stdexcept>

#include "platform/util/integer_text.h"

namespace naoloop::vision {

PatternSize parse_pattern_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("bad pattern '" + text + "': " + why + " (expected COLSxROWS, e.g. 3x3)");
  };
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) throw bad("missing 'x'");
  const auto parse_int = [&](const std::string& part) {
    const auto value = util::integer_from_text<int>(part);
    if (!value || *value < 0) throw bad("not a small positive integer");
    return *value;
  };
  PatternSize p{parse_int(text.substr(0, x)), parse_int(text.substr(x + 1))};
  if (p.cols < 2 || p.rows < 2) throw bad("need at least 2 corners each way");
  if (p.cols > 64 || p.rows > 64) throw bad("more than 64 corners in a direction");
  return p;
}

std::vector<cv::Point3d> inner_corners_m(const Checkerboard& board) {
  std::vector<cv::Point3d> out;
  out.reserve(static_cast<std::size_t>(board.num_corners()));
  for (const Eigen::Vector3d& p : board.corners_in_feet()) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

cv::Point3d cell_to_feet_m(const Checkerboard& board, double a, double b) {
  const Eigen::Vector3d p = board.cell_to_feet(a, b);
  return {p.x(), p.y(), p.z()};
}

cv::Point2d feet_to_cell(const Checkerboard& board, double x_m, double y_m) {
  const Eigen::Vector2d c = board.feet_to_cell(x_m, y_m);
  return {c.x(), c.y()};
}

}  // namespace naoloop::vision
