// OpenCV views of the camera model (camera/pinhole_camera.h: the pinhole camera with OpenCV's
// distortion, its optical frame, pixel convention and loader, written down there once), and the pose
// of the board in a camera.
//
// A board pose is the rigid transform of feet-frame points (camera/checkerboard.h) into the optical
// frame:  p_optical = R(rvec) * p_feet + tvec   (rvec: Rodrigues vector, tvec: metres).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calibration/camera/pinhole_camera.h"

namespace naoloop::vision {

using camera::CameraIntrinsics;

cv::Matx33d camera_matrix(const CameraIntrinsics& camera);
cv::Mat distortion_mat(const CameraIntrinsics& camera);  // 1x5 CV_64F, for OpenCV calls

// Normalised undistorted coordinates (x/z, y/z) -> distorted pixel.
cv::Point2d distort_normalised(const CameraIntrinsics& camera, const cv::Point2d& xy);
// Optical-frame point -> distorted pixel; z must be positive.
cv::Point2d project(const CameraIntrinsics& camera, const cv::Point3d& p_optical);
// Distorted pixel -> normalised undistorted coordinates (CameraIntrinsics::try_undistort); false
// where that has no answer.
bool undistort(const CameraIntrinsics& camera, const cv::Point2d& pixel, cv::Point2d* xy);

// A board pose in the camera (see above).
struct BoardPose {
  cv::Vec3d rvec{0, 0, 0};
  cv::Vec3d tvec{0, 0, 0};  // metres

  // The pose of a camera whose optical frame sits at `optical_in_feet` (rotation and origin of the
  // optical frame in the feet frame, T_feet_optical).
  static BoardPose from_optical_in_feet(const Eigen::Matrix3d& rotation,
                                        const Eigen::Vector3d& translation_m);

  cv::Matx33d rotation() const;
  cv::Point3d to_camera(const cv::Point3d& p_feet) const;
  // Camera centre in the feet frame.
  cv::Point3d camera_centre_feet() const;
};

}  // namespace naoloop::vision
