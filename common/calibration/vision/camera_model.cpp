#include "calibration/vision/camera_model.h"

#include <opencv2/calib3d.hpp>

namespace naoloop::vision {

cv::Matx33d camera_matrix(const CameraIntrinsics& c) {
  return {c.fx_px, 0.0, c.cx_px, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 1.0};
}

cv::Mat distortion_mat(const CameraIntrinsics& c) {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(0, i) = c.distortion[static_cast<std::size_t>(i)];
  return d;
}

cv::Point2d distort_normalised(const CameraIntrinsics& c, const cv::Point2d& xy) {
  double uv[2];
  c.distort(xy.x, xy.y, uv);
  return {uv[0], uv[1]};
}

cv::Point2d project(const CameraIntrinsics& c, const cv::Point3d& p) {
  return distort_normalised(c, {p.x / p.z, p.y / p.z});
}

bool undistort(const CameraIntrinsics& c, const cv::Point2d& pixel, cv::Point2d* xy) {
  const auto out = c.try_undistort({pixel.x, pixel.y});
  if (!out) return false;
  *xy = {out->x(), out->y()};
  return true;
}

BoardPose BoardPose::from_optical_in_feet(const Eigen::Matrix3d& rotation,
                                          const Eigen::Vector3d& translation_m) {
  const Eigen::Matrix3d feet_to_optical = rotation.transpose();
  const Eigen::Vector3d feet_in_optical = -(feet_to_optical * translation_m);
  cv::Matx33d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = feet_to_optical(i, j);
  }
  BoardPose pose;
  cv::Rodrigues(r, pose.rvec);
  pose.tvec = cv::Vec3d(feet_in_optical.x(), feet_in_optical.y(), feet_in_optical.z());
  return pose;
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

cv::Point3d BoardPose::camera_centre_feet() const {
  const cv::Vec3d c = -(rotation().t() * tvec);
  return {c[0], c[1], c[2]};
}

}  // namespace naoloop::vision
