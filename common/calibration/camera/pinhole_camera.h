// The project's one camera model: a pinhole camera with OpenCV's distortion model (k1, k2, p1, p2, k3),
// templated for ceres::Jet, and its one loader (format: config/cameras/nao_v6.yaml).
//
// A point p = (X, Y, Z) in the camera's optical frame (x right, y down, z forward, metres) maps to
//   x = X/Z, y = Y/Z, r^2 = x^2 + y^2, radial = 1 + k1 r^2 + k2 r^4 + k3 r^6
//   x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2),  y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y
//   u = fx x' + cx,  v = fy y' + cy   (pixels; OpenCV's convention: integer coordinates at pixel centres,
//                                      pixel (u, v) covers [u - 0.5, u + 0.5] x [v - 0.5, v + 0.5])
// exactly as cv::projectPoints does. OpenCV adapters (camera matrix, distortion as cv::Mat) are in
// vision/camera_model.h; this library does not use OpenCV.
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>

namespace naoloop::camera {

// The largest image side a camera or render file may set (a 8192 x 8192 image of 3 bytes is 200 MB).
constexpr int kMaxImageSidePx = 8192;
// The largest focal length a camera file may set (a 640 px wide image then sees 0.07 deg).
constexpr double kMaxFocalLengthPx = 1e6;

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
  // Throws std::invalid_argument unless both sides are in 1..kMaxImageSidePx.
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
    distort(x, y, uv_px);
    return true;
  }

  Eigen::Vector2d project(const Eigen::Vector3d& point_optical) const;  // throws behind the camera

  // Normalised undistorted coordinates (x, y) = (X/Z, Y/Z) -> distorted pixel.
  Eigen::Vector2d distort_normalized(const Eigen::Vector2d& xy) const;

  // Inverse of the distortion: the normalised image coordinates of the ray through a pixel, by Newton
  // iteration (steps to 1e-14). Empty where the model folds over or the iteration does not converge
  // (far outside the region where the distortion is invertible).
  std::optional<Eigen::Vector2d> try_undistort(const Eigen::Vector2d& uv_px) const;
  // The same; throws std::invalid_argument for such a pixel.
  Eigen::Vector2d undistort_to_normalized(const Eigen::Vector2d& uv_px) const;

  // Throws std::invalid_argument naming the field when a value is impossible: a side outside
  // 1..kMaxImageSidePx, fx or fy not in (0, kMaxFocalLengthPx], the principal point outside the image,
  // a value that is not finite.
  void validate() const;

  template <typename T>
  void distort(const T& x, const T& y, T* uv_px) const {
    const T r2 = x * x + y * y;
    const T k1(distortion[0]), k2(distortion[1]), p1(distortion[2]), p2(distortion[3]), k3(distortion[4]);
    const T radial = T(1) + r2 * (k1 + r2 * (k2 + r2 * k3));
    const T xd = x * radial + T(2) * p1 * x * y + p2 * (r2 + T(2) * x * x);
    const T yd = y * radial + p1 * (r2 + T(2) * y * y) + T(2) * p2 * x * y;
    uv_px[0] = T(fx_px) * xd + T(cx_px);
    uv_px[1] = T(fy_px) * yd + T(cy_px);
  }
};

// A camera file (format of config/cameras/nao_v6.yaml): reference_width_px, reference_height_px and
// the sections "top" and "bottom" (at least one), each with fx_px, fy_px, cx_px, cy_px and
// `distortion`, the five OpenCV coefficients [k1, k2, p1, p2, k3] written out in full (a shorter or
// longer list is refused: no coefficient is implied). The intrinsics are at the reference resolution.
// Throws util::InputError naming the file and the field (unknown keys, wrong types, values out of range).
std::map<std::string, CameraIntrinsics> load_camera_config(const std::string& path);
// One camera ("top" or "bottom") of such a file; InputError if the file does not have it.
CameraIntrinsics load_camera(const std::string& path, const std::string& name);
// config/cameras/nao_v6.yaml.
std::string default_camera_path();
std::map<std::string, CameraIntrinsics> load_default_cameras();

}  // namespace naoloop::camera
