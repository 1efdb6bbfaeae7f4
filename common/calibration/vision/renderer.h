// Synthetic camera images of the marker board on the carpet: the ground truth for the detector.
//
// REQUIRES  a board (board.h), a camera at the render resolution (camera_model.h), a board pose
//           (feet frame -> camera optical frame) with the camera above the ground, render settings
//           and a seed.
// PROVIDES  an 8-bit BGR image, the true corner pixels (distorted projection of the inner corners, in
//           corner-id order) and which of them are visible.
//
// Geometry: every pixel is the exact area integral of the scene over its square. The pixel-boundary
// grid is mapped through the inverse distortion to rays (cached per camera), the rays are cut with the
// ground plane, and a pixel whose four grid points do not all land in one square is split exactly:
// its footprint quadrilateral in board cell coordinates is clipped against each square it overlaps.
// Inside one pixel the ground-to-image map is treated as affine (its error is below 1e-3 px). Lens
// blur is a Gaussian, applied in linear light; all later steps (illumination, gamma, noise,
// quantisation, YUV422) act per pixel or symmetrically, so they leave the corner positions unbiased.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/sensor_model.h"

namespace naoloop::vision {

// Something in front of the board (a hand, a robot part): a convex polygon in pixels, flat colour.
struct Occluder {
  std::vector<cv::Point2d> polygon_px;
  Rgb colour{200, 200, 200};
};

// How a frame looks: the sensor's settings (sensor_model.h: exposure, blur, noise, gamma, YUV422;
// the board's colours are what `saturation` pulls towards grey) and the scene's.
struct RenderSettings : SensorSettings {
  Rgb background{175, 175, 170};             // above the horizon and beyond the carpet
  double carpet_radius_m = 6.0;              // carpet extent around the marker origin
  double random_occluder_probability = 0.0;  // chance of one random occluder over the board
  std::vector<Occluder> occluders;           // always drawn

  // No variation, no blur, no noise, linear output, no YUV422: the pure area-integrated scene.
  static RenderSettings ideal();
  void validate() const;  // throws std::invalid_argument
};

// Reads render settings (format of config/vision/render.yaml); absent fields keep their defaults.
RenderSettings load_render_settings(const std::string& path);
std::string default_render_settings_path();

struct RenderedFrame {
  cv::Mat bgr;                          // CV_8UC3
  std::vector<cv::Point2d> corners_px;  // true corner pixels, corner-id order (NaN behind the camera)
  std::vector<bool> corner_visible;     // inside [0, w-1] x [0, h-1], in front, not occluded
  std::vector<Occluder> occluders;      // all occluders drawn (given and random)
  // The values drawn for this frame.
  double exposure = 1.0;
  double saturation = 1.0;
  double blur_sigma_px = 0.0;
  double read_noise_dn = 0.0;
  double vignetting = 0.0;

  bool all_corners_visible() const;
  int visible_count() const;
};

class BoardRenderer {
 public:
  // `camera` is at the resolution to render. Precomputes the rays of the pixel-boundary grid.
  BoardRenderer(Checkerboard board, CameraIntrinsics camera);

  const Checkerboard& board() const { return board_; }
  const CameraIntrinsics& camera() const { return camera_; }

  // Throws std::invalid_argument for a pose with the camera on or below the ground.
  RenderedFrame render(const BoardPose& pose, const RenderSettings& settings, std::uint64_t seed) const;

  // True corner pixels (distorted projection), corner-id order; NaN for corners behind the camera.
  std::vector<cv::Point2d> project_corners(const BoardPose& pose) const;

 private:
  Checkerboard board_;
  CameraIntrinsics camera_;
  cv::Mat grid_rays_;  // (h+1) x (w+1) CV_64FC2: normalised undistorted coordinates of pixel-boundary points
};

}  // namespace naoloop::vision
