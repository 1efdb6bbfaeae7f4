// Pinhole camera with OpenCV's distortion model (k1, k2, p1, p2, k3), as in config/cameras/*.yaml.
//
// Camera optical frame: x right, y down, z forward (metres). Pixel coordinates follow OpenCV: integer
// coordinates at pixel centres, pixel (u, v) covers [u - 0.5, u + 0.5] x [v - 0.5, v + 0.5].
// A board pose is the rigid transform of marker-frame points into the optical frame:
//   p_camera = R(rvec) * p_marker + tvec        (rvec: Rodrigues vector, tvec: metres)
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>

namespace naoloop::vision {

struct CameraIntrinsics {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 598.0;
  double fy_px = 598.0;
  double cx_px = 320.0;
  double cy_px = 240.0;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // k1, k2, p1, p2, k3

  cv::Matx33d camera_matrix() const;
  cv::Mat distortion_mat() const;  // 1x5 CV_64F, for OpenCV calls

  // The same camera at another resolution: fx, cx scale with the width ratio, fy, cy with the height
  // ratio, the distortion coefficients stay (the rule written in config/cameras/nao_v6.yaml).
  CameraIntrinsics scaled_to(int width_px, int height_px) const;

  // Normalised undistorted coordinates (x/z, y/z) -> distorted pixel.
  cv::Point2d distort_normalised(const cv::Point2d& xy) const;
  // Camera-frame point -> distorted pixel; z must be positive.
  cv::Point2d project(const cv::Point3d& p_camera) const;
  // Distorted pixel -> normalised undistorted coordinates by Newton iteration (to 1e-12).
  // Returns false where the iteration does not converge (far outside the valid model region).
  bool undistort(const cv::Point2d& pixel, cv::Point2d* xy) const;

  void validate() const;  // throws std::invalid_argument
};

// A board pose in the camera (see above).
struct BoardPose {
  cv::Vec3d rvec{0, 0, 0};
  cv::Vec3d tvec{0, 0, 0};  // metres

  cv::Matx33d rotation() const;
  cv::Point3d to_camera(const cv::Point3d& p_marker) const;
  // Camera centre in the marker frame.
  cv::Point3d camera_centre_marker() const;
};

// Reads one camera ("top" or "bottom") of a camera file (format of config/cameras/nao_v6.yaml) at
// the file's reference resolution. Throws std::runtime_error naming the file and field.
CameraIntrinsics load_camera_yaml(const std::string& path, const std::string& camera);

// The project's default camera file (config/cameras/nao_v6.yaml).
std::string default_camera_path();

}  // namespace naoloop::vision
