#include "camera/pinhole_camera.h"
#include "util/config_dir.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace naoloop::camera {

CameraIntrinsics CameraIntrinsics::scaled_to(int width, int height) const {
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  CameraIntrinsics out = *this;
  const double sx = static_cast<double>(width) / width_px;
  const double sy = static_cast<double>(height) / height_px;
  out.fx_px *= sx;
  out.cx_px *= sx;
  out.fy_px *= sy;
  out.cy_px *= sy;
  out.width_px = width;
  out.height_px = height;
  return out;
}

Eigen::Vector2d CameraIntrinsics::project(const Eigen::Vector3d& point_optical) const {
  Eigen::Vector2d uv;
  if (!project(point_optical.data(), uv.data())) throw std::invalid_argument("point behind the camera");
  return uv;
}

Eigen::Vector2d CameraIntrinsics::undistort_to_normalized(const Eigen::Vector2d& uv_px) const {
  const Eigen::Vector2d target((uv_px.x() - cx_px) / fx_px, (uv_px.y() - cy_px) / fy_px);
  const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3],
               k3 = distortion[4];
  auto distort = [&](const Eigen::Vector2d& p, Eigen::Matrix2d* jac) {
    const double x = p.x(), y = p.y(), r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial = k1 + r2 * (2 * k2 + 3 * k3 * r2);  // d radial / d r2
    if (jac != nullptr) {
      (*jac)(0, 0) = radial + x * dradial * 2 * x + 2 * p1 * y + p2 * 6 * x;
      (*jac)(0, 1) = x * dradial * 2 * y + 2 * p1 * x + p2 * 2 * y;
      (*jac)(1, 0) = y * dradial * 2 * x + p1 * 2 * x + 2 * p2 * y;
      (*jac)(1, 1) = radial + y * dradial * 2 * y + p1 * 6 * y + 2 * p2 * x;
    }
    return Eigen::Vector2d(x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
                           y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y);
  };
  Eigen::Vector2d p = target;
  for (int i = 0; i < 50; ++i) {
    Eigen::Matrix2d jac;
    const Eigen::Vector2d err = distort(p, &jac) - target;
    if (err.norm() < 1e-15) break;
    p -= jac.inverse() * err;
  }
  const Eigen::Vector2d err = distort(p, nullptr) - target;
  if (!(err.norm() < 1e-12)) {
    throw std::invalid_argument("pixel (" + std::to_string(uv_px.x()) + ", " + std::to_string(uv_px.y()) +
                                ") cannot be undistorted with this camera's distortion");
  }
  return p;
}

namespace {

double require_double(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (!node[key]) throw std::invalid_argument(where + ": missing field '" + key + "'");
  try {
    return node[key].as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": field '" + key + "' is not a number");
  }
}

}  // namespace

std::map<std::string, CameraIntrinsics> load_camera_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("cannot read camera config '" + path + "': " + e.what());
  }
  const int width = static_cast<int>(require_double(root, "reference_width_px", path));
  const int height = static_cast<int>(require_double(root, "reference_height_px", path));
  std::map<std::string, CameraIntrinsics> out;
  for (const char* name : {"top", "bottom"}) {
    const YAML::Node cam = root[name];
    if (!cam) continue;
    const std::string where = path + " (" + name + ")";
    CameraIntrinsics c;
    c.fx_px = require_double(cam, "fx_px", where);
    c.fy_px = require_double(cam, "fy_px", where);
    c.cx_px = require_double(cam, "cx_px", where);
    c.cy_px = require_double(cam, "cy_px", where);
    c.width_px = width;
    c.height_px = height;
    if (cam["distortion"]) {
      const auto d = cam["distortion"].as<std::vector<double>>();
      if (d.size() > 5) throw std::invalid_argument(where + ": distortion has more than 5 coefficients");
      for (std::size_t i = 0; i < d.size(); ++i) c.distortion[i] = d[i];
    }
    out[name] = c;
  }
  if (out.empty()) throw std::invalid_argument(path + ": no 'top' or 'bottom' camera");
  return out;
}

std::map<std::string, CameraIntrinsics> load_default_cameras() {
  return load_camera_config(util::config_path("cameras/nao_v6.yaml"));
}

}  // namespace naoloop::camera
