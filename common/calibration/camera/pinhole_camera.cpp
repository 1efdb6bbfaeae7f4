#include "calibration/camera/pinhole_camera.h"

#include <cmath>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/util/config_dir.h"

namespace naoloop::camera {
namespace {

constexpr int kMaxNewtonIterations = 60;
constexpr double kNewtonStepTolerance = 1e-14;  // |dx| + |dy|, normalised coordinates
constexpr double kMinJacobianDeterminant = 1e-9;
constexpr double kUnconvergedTolerancePx = 1e-9;  // re-projection error still accepted after the iterations

void check_side(int side_px, const char* name) {
  if (side_px < 1 || side_px > kMaxImageSidePx) {
    throw std::invalid_argument(std::string("camera ") + name + " must be in 1.." +
                                std::to_string(kMaxImageSidePx) + " px (kMaxImageSidePx), got " +
                                std::to_string(side_px));
  }
}

}  // namespace

CameraIntrinsics CameraIntrinsics::scaled_to(int width, int height) const {
  check_side(width, "width");
  check_side(height, "height");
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

Eigen::Vector2d CameraIntrinsics::distort_normalized(const Eigen::Vector2d& xy) const {
  Eigen::Vector2d uv;
  distort(xy.x(), xy.y(), uv.data());
  return uv;
}

std::optional<Eigen::Vector2d> CameraIntrinsics::try_undistort(const Eigen::Vector2d& uv_px) const {
  const auto& [k1, k2, p1, p2, k3] = distortion;
  const double tx = (uv_px.x() - cx_px) / fx_px;
  const double ty = (uv_px.y() - cy_px) / fy_px;
  double x = tx, y = ty;
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double drad = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);  // d radial / d r2
    const double fx = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x) - tx;
    const double fy = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y - ty;
    const double jxx = radial + 2.0 * x * x * drad + 2.0 * p1 * y + 6.0 * p2 * x;
    const double jxy = 2.0 * x * y * drad + 2.0 * p1 * x + 2.0 * p2 * y;
    const double jyx = jxy;
    const double jyy = radial + 2.0 * y * y * drad + 6.0 * p1 * y + 2.0 * p2 * x;
    const double det = jxx * jyy - jxy * jyx;
    if (!(det > kMinJacobianDeterminant)) return std::nullopt;  // the model folds over here
    const double dx = (jyy * fx - jxy * fy) / det;
    const double dy = (jxx * fy - jyx * fx) / det;
    x -= dx;
    y -= dy;
    if (std::abs(dx) + std::abs(dy) < kNewtonStepTolerance) return Eigen::Vector2d(x, y);
  }
  const Eigen::Vector2d back = distort_normalized({x, y});
  if (!((back - uv_px).norm() < kUnconvergedTolerancePx)) return std::nullopt;
  return Eigen::Vector2d(x, y);
}

Eigen::Vector2d CameraIntrinsics::undistort_to_normalized(const Eigen::Vector2d& uv_px) const {
  const auto xy = try_undistort(uv_px);
  if (!xy) {
    throw std::invalid_argument("pixel (" + std::to_string(uv_px.x()) + ", " + std::to_string(uv_px.y()) +
                                ") cannot be undistorted with this camera's distortion");
  }
  return *xy;
}

void CameraIntrinsics::validate() const {
  check_side(width_px, "width");
  check_side(height_px, "height");
  if (!(fx_px > 0.0 && fx_px <= kMaxFocalLengthPx) || !(fy_px > 0.0 && fy_px <= kMaxFocalLengthPx)) {
    throw std::invalid_argument("camera focal lengths fx_px, fy_px must be in (0, 1e6] (kMaxFocalLengthPx)");
  }
  if (!(cx_px >= 0.0 && cx_px <= width_px) || !(cy_px >= 0.0 && cy_px <= height_px)) {
    throw std::invalid_argument("camera principal point cx_px, cy_px must lie inside the image");
  }
  for (double d : distortion) {
    if (!std::isfinite(d)) throw std::invalid_argument("camera distortion not finite");
  }
}

std::map<std::string, CameraIntrinsics> load_camera_config(const std::string& path) {
  const config::Fields root = config::YamlFile::load(path).root();
  root.allow_only({"reference_width_px", "reference_height_px", "top", "bottom"});
  const int width = root.integer("reference_width_px", 1, kMaxImageSidePx);
  const int height = root.integer("reference_height_px", 1, kMaxImageSidePx);
  std::map<std::string, CameraIntrinsics> out;
  for (const char* name : {"top", "bottom"}) {
    const auto cam = root.optional_map(name);
    if (!cam) continue;
    cam->allow_only({"fx_px", "fy_px", "cx_px", "cy_px", "distortion"});
    CameraIntrinsics c;
    c.width_px = width;
    c.height_px = height;
    c.fx_px = cam->number("fx_px", config::Range::positive(kMaxFocalLengthPx));
    c.fy_px = cam->number("fy_px", config::Range::positive(kMaxFocalLengthPx));
    c.cx_px = cam->number("cx_px", config::Range::closed(0.0, width));
    c.cy_px = cam->number("cy_px", config::Range::closed(0.0, height));
    const std::vector<double> d = cam->numbers("distortion", 5, 5, config::Range::finite());
    for (std::size_t i = 0; i < 5; ++i) c.distortion[i] = d[i];
    out[name] = c;
  }
  if (out.empty()) throw root.error("", "has no 'top' or 'bottom' camera");
  return out;
}

CameraIntrinsics load_camera(const std::string& path, const std::string& name) {
  const auto cameras = load_camera_config(path);
  const auto it = cameras.find(name);
  if (it == cameras.end()) {
    throw util::InputError(path, name, "no such camera in the file (cameras: top, bottom)");
  }
  return it->second;
}

std::string default_camera_path() { return util::config_path("cameras/nao_v6.yaml"); }

std::map<std::string, CameraIntrinsics> load_default_cameras() {
  return load_camera_config(default_camera_path());
}

}  // namespace naoloop::camera
