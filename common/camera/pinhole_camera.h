// Pinhole camera with OpenCV's distortion model (k1, k2, p1, p2, k3), templated for ceres::Jet.
//
// A point p = (X, Y, Z) in the camera's optical frame (x right, y down, z forward) maps to
//   x = X/Z, y = Y/Z, r^2 = x^2 + y^2, radial = 1 + k1 r^2 + k2 r^4 + k3 r^6
//   x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2),  y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y
//   u = fx x' + cx,  v = fy y' + cy   (pixels; OpenCV's convention: integer coordinates at pixel centres)
// exactly as cv::projectPoints does.
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>

namespace naoloop::camera {

struct CameraIntrinsics {
  double fx_px = 598.0;
  double fy_px = 598.0;
  double cx_px = 320.0;
  double cy_px = 240.0;
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3
  int width_px = 640;
  int height_px = 480;

  // The same camera at another resolution: fx, fy, cx, cy scale with the width and height ratios
  // (the convention of config/cameras/*.yaml); distortion is resolution independent.
  CameraIntrinsics scaled_to(int width_px, int height_px) const;

  bool inside_image(const Eigen::Vector2d& uv_px, double margin_px = 0.0) const {
    return uv_px.x() >= margin_px && uv_px.y() >= margin_px && uv_px.x() <= width_px - 1 - margin_px &&
           uv_px.y() <= height_px - 1 - margin_px;
  }

  // Project a point in the optical frame to pixels. Returns false for points at or behind the
  // camera (z <= 1e-6 m); uv is then left untouched.
  template <typename T>
  bool project(const T* point_optical, T* uv_px) const {
    const T& z = point_optical[2];
    if (!(z > T(1e-6))) return false;
    const T x = point_optical[0] / z;
    const T y = point_optical[1] / z;
    const T r2 = x * x + y * y;
    const T k1(distortion[0]), k2(distortion[1]), p1(distortion[2]), p2(distortion[3]), k3(distortion[4]);
    const T radial = T(1) + r2 * (k1 + r2 * (k2 + r2 * k3));
    const T xd = x * radial + T(2) * p1 * x * y + p2 * (r2 + T(2) * x * x);
    const T yd = y * radial + p1 * (r2 + T(2) * y * y) + T(2) * p2 * x * y;
    uv_px[0] = T(fx_px) * xd + T(cx_px);
    uv_px[1] = T(fy_px) * yd + T(cy_px);
    return true;
  }

  Eigen::Vector2d project(const Eigen::Vector3d& point_optical) const;  // throws behind the camera

  // Inverse of the distortion: the normalised image coordinates (x, y) = (X/Z, Y/Z) of the ray
  // through a pixel. Newton iterations to 1e-14; throws std::invalid_argument if the pixel is
  // outside the region where the distortion is invertible.
  Eigen::Vector2d undistort_to_normalized(const Eigen::Vector2d& uv_px) const;
};

// Intrinsics per camera name ("top", "bottom") from a config/cameras/*.yaml file, at the file's
// reference resolution. Throws std::invalid_argument naming the file and the missing field.
std::map<std::string, CameraIntrinsics> load_camera_config(const std::string& path);
// config/cameras/nao_v6.yaml.
std::map<std::string, CameraIntrinsics> load_default_cameras();

}  // namespace naoloop::camera
