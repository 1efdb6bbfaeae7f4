#include "camera/checkerboard.h"
#include "util/config_dir.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace naoloop::camera {

Eigen::Vector3d Checkerboard::corner_in_feet(int id) const {
  if (id < 0 || id >= num_corners()) {
    throw std::out_of_range("corner id " + std::to_string(id) + " out of range 0.." +
                            std::to_string(num_corners() - 1));
  }
  const int row = id / inner_cols();
  const int col = id % inner_cols();
  const double x_local = (0.5 * (inner_rows() - 1) - row) * square_size_m;
  const double y_local = (0.5 * (inner_cols() - 1) - col) * square_size_m;
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return center_in_feet_m + Eigen::Vector3d(c * x_local - s * y_local, s * x_local + c * y_local, 0.0);
}

std::vector<Eigen::Vector3d> Checkerboard::corners_in_feet() const {
  std::vector<Eigen::Vector3d> out;
  for (int id = 0; id < num_corners(); ++id) out.push_back(corner_in_feet(id));
  return out;
}

Checkerboard load_checkerboard(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("cannot read marker config '" + path + "': " + e.what());
  }
  auto get = [&](const char* key) {
    if (!root[key]) throw std::invalid_argument(path + ": missing field '" + std::string(key) + "'");
    try {
      return root[key].as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(path + ": field '" + std::string(key) + "' is not a number");
    }
  };
  auto rgb = [&](const char* key, std::array<int, 3> fallback) {
    if (!root[key]) return fallback;
    const auto v = root[key].as<std::vector<int>>();
    if (v.size() != 3)
      throw std::invalid_argument(path + ": field '" + std::string(key) + "' needs 3 values");
    return std::array<int, 3>{v[0], v[1], v[2]};
  };
  Checkerboard b;
  b.squares_x = static_cast<int>(get("squares_x"));
  b.squares_y = static_cast<int>(get("squares_y"));
  if (b.squares_x < 2 || b.squares_y < 2)
    throw std::invalid_argument(path + ": a board needs at least 2x2 squares");
  b.square_size_m = get("square_size_mm") * 1e-3;
  if (!(b.square_size_m > 0)) throw std::invalid_argument(path + ": square_size_mm must be positive");
  b.center_in_feet_m = Eigen::Vector3d(get("center_x_mm") * 1e-3, get("center_y_mm") * 1e-3,
                                       root["center_z_mm"] ? root["center_z_mm"].as<double>() * 1e-3 : 0.0);
  b.yaw_rad = (root["yaw_deg"] ? root["yaw_deg"].as<double>() : 0.0) * M_PI / 180.0;
  b.colour_a_rgb = rgb("colour_a_rgb", b.colour_a_rgb);
  b.colour_b_rgb = rgb("colour_b_rgb", b.colour_b_rgb);
  b.carpet_rgb = rgb("carpet_rgb", b.carpet_rgb);
  return b;
}

Checkerboard load_default_checkerboard() {
  return load_checkerboard(util::config_path("markers/default_board.yaml"));
}

}  // namespace naoloop::camera
