#include "calibration/camera/checkerboard.h"

#include <cmath>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"
#include "platform/util/config_dir.h"

namespace naoloop::camera {
namespace {

constexpr double kMmPerM = 1e3;

Rgb read_rgb(const config::Fields& fields, const std::string& key, const Rgb& fallback) {
  if (!fields.has(key)) return fallback;
  const std::vector<double> v = fields.numbers(key, 3, 3, config::Range::closed(0.0, 255.0));
  return {v[0], v[1], v[2]};
}

}  // namespace

Eigen::Vector3d Checkerboard::corner_in_feet(int id) const {
  if (id < 0 || id >= num_corners()) {
    throw std::out_of_range("corner id " + std::to_string(id) + " out of range 0.." +
                            std::to_string(num_corners() - 1));
  }
  return cell_to_feet(id / inner_cols() + 1.0, id % inner_cols() + 1.0);
}

std::vector<Eigen::Vector3d> Checkerboard::corners_in_feet() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(num_corners()));
  for (int id = 0; id < num_corners(); ++id) out.push_back(corner_in_feet(id));
  return out;
}

Eigen::Vector3d Checkerboard::cell_to_feet(double a, double b) const {
  const double lx = (0.5 * squares_x - a) * square_size_m;  // board-local offset from the centre, unrotated
  const double ly = (0.5 * squares_y - b) * square_size_m;
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {center_in_feet_m.x() + c * lx - s * ly, center_in_feet_m.y() + s * lx + c * ly, 0.0};
}

Eigen::Vector2d Checkerboard::feet_to_cell(double x_m, double y_m) const {
  const double dx = x_m - center_in_feet_m.x(), dy = y_m - center_in_feet_m.y();
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  return {0.5 * squares_x - lx / square_size_m, 0.5 * squares_y - ly / square_size_m};
}

void Checkerboard::validate() const {
  if (squares_x < kMinBoardSquares || squares_y < kMinBoardSquares || squares_x > kMaxBoardSquares ||
      squares_y > kMaxBoardSquares) {
    throw std::invalid_argument(
        "board needs 3..65 squares each way (squares_x, squares_y; kMaxBoardSquares)");
  }
  if (!(square_size_m > 0.0 && square_size_m * kMmPerM <= kMaxSquareSizeMm)) {
    throw std::invalid_argument("board square size must be in (0, 2000] mm (kMaxSquareSizeMm)");
  }
  if (!center_in_feet_m.allFinite() || !std::isfinite(yaw_rad)) {
    throw std::invalid_argument("board centre and yaw must be finite");
  }
}

Checkerboard load_checkerboard(const std::string& path) {
  const config::Fields root = config::YamlFile::load(path).root();
  root.allow_only({"squares_x", "squares_y", "square_size_mm", "center_x_mm", "center_y_mm", "yaw_deg",
                   "style", "colour_a_rgb", "colour_b_rgb", "carpet_rgb"});
  Checkerboard b;
  b.squares_x = root.integer("squares_x", kMinBoardSquares, kMaxBoardSquares);
  b.squares_y = root.integer("squares_y", kMinBoardSquares, kMaxBoardSquares);
  b.square_size_m = root.number("square_size_mm", config::Range::positive(kMaxSquareSizeMm)) * 1e-3;
  const config::Range centre = config::Range::closed(-kMaxBoardCentreMm, kMaxBoardCentreMm);
  b.center_in_feet_m = Eigen::Vector3d(root.number("center_x_mm", centre) * 1e-3,
                                       root.number("center_y_mm", centre) * 1e-3, 0.0);
  b.yaw_rad = util::deg_to_rad(root.number_or("yaw_deg", 0.0, config::Range::closed(-360.0, 360.0)));
  b.colour_a = read_rgb(root, "colour_a_rgb", b.colour_a);
  b.colour_b = read_rgb(root, "colour_b_rgb", b.colour_b);
  b.carpet = read_rgb(root, "carpet_rgb", b.carpet);
  if (root.choice_or("style", "colour", {"colour", "black_white"}) == "black_white") {
    b.colour_a = {0, 0, 0};
    b.colour_b = {255, 255, 255};
  }
  return b;
}

std::string default_board_path() { return util::config_path("markers/default_board.yaml"); }

Checkerboard load_default_checkerboard() { return load_checkerboard(default_board_path()); }

}  // namespace naoloop::camera
