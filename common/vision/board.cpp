#include "vision/board.h"
#include "util/config_dir.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace naoloop::vision {

namespace {

constexpr double kPi = 3.14159265358979323846;

Rgb read_rgb(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) {
    throw std::runtime_error("field '" + field + "' must be a list of three numbers 0..255");
  }
  Rgb c{node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
  for (double v : {c.r, c.g, c.b}) {
    if (!(v >= 0.0 && v <= 255.0))
      throw std::runtime_error("field '" + field + "' has a value outside 0..255");
  }
  return c;
}

template <typename T>
T required(const YAML::Node& root, const std::string& field) {
  const YAML::Node node = root[field];
  if (!node) throw std::runtime_error("missing field '" + field + "'");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error("field '" + field + "' has the wrong type");
  }
}

}  // namespace

PatternSize parse_pattern_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("bad pattern '" + text + "': " + why + " (expected COLSxROWS, e.g. 3x3)");
  };
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) throw bad("missing 'x'");
  const auto parse_int = [&](const std::string& part) {
    if (part.empty() || part.size() > 3) throw bad("not a small positive integer");
    for (char ch : part) {
      if (ch < '0' || ch > '9') throw bad("not a small positive integer");
    }
    return std::stoi(part);
  };
  PatternSize p{parse_int(text.substr(0, x)), parse_int(text.substr(x + 1))};
  if (p.cols < 2 || p.rows < 2) throw bad("need at least 2 corners each way");
  if (p.cols > 64 || p.rows > 64) throw bad("more than 64 corners in a direction");
  return p;
}

std::vector<cv::Point3d> BoardDefinition::inner_corners_m() const {
  const PatternSize p = pattern();
  std::vector<cv::Point3d> out;
  out.reserve(static_cast<std::size_t>(p.count()));
  for (int r = 0; r < p.rows; ++r) {
    for (int c = 0; c < p.cols; ++c) out.push_back(cell_to_marker_m(r + 1.0, c + 1.0));
  }
  return out;
}

cv::Point3d BoardDefinition::cell_to_marker_m(double a, double b) const {
  const double s = square_size_mm * 1e-3;
  const double lx = (0.5 * squares_x - a) * s;  // board-local offset from the centre, unrotated
  const double ly = (0.5 * squares_y - b) * s;
  const double yaw = yaw_deg * kPi / 180.0;
  const double c = std::cos(yaw), sn = std::sin(yaw);
  return {center_x_mm * 1e-3 + c * lx - sn * ly, center_y_mm * 1e-3 + sn * lx + c * ly, 0.0};
}

cv::Point2d BoardDefinition::marker_to_cell(double x_m, double y_m) const {
  const double s = square_size_mm * 1e-3;
  const double dx = x_m - center_x_mm * 1e-3, dy = y_m - center_y_mm * 1e-3;
  const double yaw = yaw_deg * kPi / 180.0;
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const double lx = c * dx + sn * dy, ly = -sn * dx + c * dy;
  return {0.5 * squares_x - lx / s, 0.5 * squares_y - ly / s};
}

void BoardDefinition::validate() const {
  if (squares_x < 3 || squares_y < 3 || squares_x > 65 || squares_y > 65) {
    throw std::invalid_argument("board needs 3..65 squares each way (squares_x, squares_y)");
  }
  if (!(square_size_mm > 0.0) || !std::isfinite(square_size_mm)) {
    throw std::invalid_argument("board square_size_mm must be positive");
  }
  if (!std::isfinite(center_x_mm) || !std::isfinite(center_y_mm) || !std::isfinite(yaw_deg)) {
    throw std::invalid_argument("board centre and yaw must be finite");
  }
}

BoardDefinition load_board_yaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("cannot read board file '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("board file '" + path + "' is not valid YAML: " + e.what());
  }
  BoardDefinition b;
  try {
    b.squares_x = required<int>(root, "squares_x");
    b.squares_y = required<int>(root, "squares_y");
    b.square_size_mm = required<double>(root, "square_size_mm");
    b.center_x_mm = required<double>(root, "center_x_mm");
    b.center_y_mm = required<double>(root, "center_y_mm");
    if (root["yaw_deg"]) b.yaw_deg = required<double>(root, "yaw_deg");
    if (root["colour_a_rgb"]) b.colour_a = read_rgb(root["colour_a_rgb"], "colour_a_rgb");
    if (root["colour_b_rgb"]) b.colour_b = read_rgb(root["colour_b_rgb"], "colour_b_rgb");
    if (root["carpet_rgb"]) b.carpet = read_rgb(root["carpet_rgb"], "carpet_rgb");
    if (root["style"]) {
      const auto style = required<std::string>(root, "style");
      if (style == "black_white") {
        b.colour_a = {0, 0, 0};
        b.colour_b = {255, 255, 255};
      } else if (style != "colour") {
        throw std::runtime_error("field 'style' must be 'colour' or 'black_white', not '" + style + "'");
      }
    }
    b.validate();
  } catch (const std::exception& e) {
    throw std::runtime_error("board file '" + path + "': " + e.what());
  }
  return b;
}

std::string default_board_path() { return util::config_path("markers/default_board.yaml"); }

}  // namespace naoloop::vision
