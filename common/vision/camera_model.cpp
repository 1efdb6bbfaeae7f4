#include "vision/camera_model.h"
#include "util/config_dir.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace naoloop::vision {

cv::Matx33d CameraIntrinsics::camera_matrix() const {
  return {fx_px, 0.0, cx_px, 0.0, fy_px, cy_px, 0.0, 0.0, 1.0};
}

cv::Mat CameraIntrinsics::distortion_mat() const {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(0, i) = distortion[static_cast<std::size_t>(i)];
  return d;
}

CameraIntrinsics CameraIntrinsics::scaled_to(int width, int height) const {
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  CameraIntrinsics c = *this;
  const double sx = static_cast<double>(width) / width_px;
  const double sy = static_cast<double>(height) / height_px;
  c.width_px = width;
  c.height_px = height;
  c.fx_px *= sx;
  c.cx_px *= sx;
  c.fy_px *= sy;
  c.cy_px *= sy;
  return c;
}

cv::Point2d CameraIntrinsics::distort_normalised(const cv::Point2d& xy) const {
  const auto& [k1, k2, p1, p2, k3] = distortion;
  const double x = xy.x, y = xy.y;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return {fx_px * xd + cx_px, fy_px * yd + cy_px};
}

cv::Point2d CameraIntrinsics::project(const cv::Point3d& p) const {
  return distort_normalised({p.x / p.z, p.y / p.z});
}

bool CameraIntrinsics::undistort(const cv::Point2d& pixel, cv::Point2d* xy) const {
  const auto& [k1, k2, p1, p2, k3] = distortion;
  const double tx = (pixel.x - cx_px) / fx_px;
  const double ty = (pixel.y - cy_px) / fy_px;
  double x = tx, y = ty;
  for (int it = 0; it < 60; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double drad = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);
    const double fx = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x) - tx;
    const double fy = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y - ty;
    const double jxx = radial + 2.0 * x * x * drad + 2.0 * p1 * y + 6.0 * p2 * x;
    const double jxy = 2.0 * x * y * drad + 2.0 * p1 * x + 2.0 * p2 * y;
    const double jyx = jxy;
    const double jyy = radial + 2.0 * y * y * drad + 6.0 * p1 * y + 2.0 * p2 * x;
    const double det = jxx * jyy - jxy * jyx;
    if (!(det > 1e-9)) return false;  // the model folds over here
    const double dx = (jyy * fx - jxy * fy) / det;
    const double dy = (jxx * fy - jyx * fx) / det;
    x -= dx;
    y -= dy;
    if (std::abs(dx) + std::abs(dy) < 1e-14) {
      *xy = {x, y};
      return true;
    }
  }
  const cv::Point2d back = distort_normalised({x, y});
  *xy = {x, y};
  return std::hypot(back.x - pixel.x, back.y - pixel.y) < 1e-9;
}

void CameraIntrinsics::validate() const {
  if (width_px <= 0 || height_px <= 0) throw std::invalid_argument("camera image size must be positive");
  if (!(fx_px > 0.0) || !(fy_px > 0.0)) throw std::invalid_argument("camera focal lengths must be positive");
  if (!std::isfinite(cx_px) || !std::isfinite(cy_px)) throw std::invalid_argument("camera centre not finite");
  for (double d : distortion) {
    if (!std::isfinite(d)) throw std::invalid_argument("camera distortion not finite");
  }
}

cv::Matx33d BoardPose::rotation() const {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  return r;
}

cv::Point3d BoardPose::to_camera(const cv::Point3d& p) const {
  const cv::Vec3d q = rotation() * cv::Vec3d(p.x, p.y, p.z) + tvec;
  return {q[0], q[1], q[2]};
}

cv::Point3d BoardPose::camera_centre_marker() const {
  const cv::Vec3d c = -(rotation().t() * tvec);
  return {c[0], c[1], c[2]};
}

CameraIntrinsics load_camera_yaml(const std::string& path, const std::string& camera) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("cannot read camera file '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("camera file '" + path + "' is not valid YAML: " + e.what());
  }
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("camera file '" + path + "': " + why);
  };
  const auto number = [&](const YAML::Node& node, const std::string& field) {
    if (!node[field]) throw fail("missing field '" + field + "'");
    try {
      return node[field].as<double>();
    } catch (const YAML::Exception&) {
      throw fail("field '" + field + "' is not a number");
    }
  };
  if (camera != "top" && camera != "bottom")
    throw fail("camera must be 'top' or 'bottom', not '" + camera + "'");
  const YAML::Node cam = root[camera];
  if (!cam || !cam.IsMap()) throw fail("missing section '" + camera + "'");
  CameraIntrinsics c;
  c.width_px = static_cast<int>(number(root, "reference_width_px"));
  c.height_px = static_cast<int>(number(root, "reference_height_px"));
  c.fx_px = number(cam, "fx_px");
  c.fy_px = number(cam, "fy_px");
  c.cx_px = number(cam, "cx_px");
  c.cy_px = number(cam, "cy_px");
  const YAML::Node d = cam["distortion"];
  if (!d || !d.IsSequence() || d.size() != 5)
    throw fail("'" + camera + ".distortion' must list k1, k2, p1, p2, k3");
  for (std::size_t i = 0; i < 5; ++i) c.distortion[i] = d[i].as<double>();
  try {
    c.validate();
  } catch (const std::exception& e) {
    throw fail(e.what());
  }
  return c;
}

std::string default_camera_path() { return util::config_path("cameras/nao_v6.yaml"); }

}  // namespace naoloop::vision
