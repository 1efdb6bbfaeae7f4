// Pinhole camera (against OpenCV) and the checkerboard marker.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/calib3d.hpp>
#include <random>

#include "calibration/camera/checkerboard.h"
#include "calibration/camera/pinhole_camera.h"

namespace naoloop::camera {
namespace {

CameraIntrinsics strongly_distorted() {
  CameraIntrinsics c;
  c.fx_px = 545.9;
  c.fy_px = 551.0;
  c.cx_px = 324.9;
  c.cy_px = 201.6;
  c.distortion = {0.08, -0.12, 0.001, -0.0015, 0.02};
  return c;
}

TEST(PinholeCamera, ProjectsLikeOpenCv) {
  const CameraIntrinsics c = strongly_distorted();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.6, 0.6), z(0.3, 3.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 100; ++i) {
    const double depth = z(rng);
    points.emplace_back(u(rng) * depth, u(rng) * depth, depth);
  }
  const cv::Matx33d k(c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  const std::vector<double> dist(c.distortion.begin(), c.distortion.end());
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, dist, expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d uv = c.project(Eigen::Vector3d(points[i].x, points[i].y, points[i].z));
    EXPECT_NEAR(uv.x(), expected[i].x, 1e-9);
    EXPECT_NEAR(uv.y(), expected[i].y, 1e-9);
  }
  EXPECT_THROW(c.project(Eigen::Vector3d(0, 0, -1)), std::invalid_argument);
}

TEST(PinholeCamera, UndistortInvertsProjection) {
  const CameraIntrinsics c = strongly_distorted();
  for (double x : {-0.5, -0.1, 0.0, 0.3, 0.55}) {
    for (double y : {-0.4, 0.0, 0.35}) {
      const Eigen::Vector2d uv = c.project(Eigen::Vector3d(x, y, 1.0));
      const Eigen::Vector2d back = c.undistort_to_normalized(uv);
      EXPECT_NEAR(back.x(), x, 1e-12);
      EXPECT_NEAR(back.y(), y, 1e-12);
    }
  }
}

TEST(PinholeCamera, ConfigAndScaling) {
  const auto cams = load_default_cameras();
  ASSERT_EQ(cams.count("top"), 1u);
  ASSERT_EQ(cams.count("bottom"), 1u);
  const CameraIntrinsics half = cams.at("bottom").scaled_to(320, 240);
  EXPECT_DOUBLE_EQ(half.fx_px, cams.at("bottom").fx_px / 2);
  EXPECT_DOUBLE_EQ(half.cy_px, cams.at("bottom").cy_px / 2);
  EXPECT_EQ(half.width_px, 320);
  const std::string path = ::testing::TempDir() + "/bad_camera.yaml";
  std::ofstream(path) << "reference_width_px: 640\nreference_height_px: 480\ntop:\n  fx_px: 598\n";
  try {
    load_camera_config(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fy_px"), std::string::npos) << e.what();
  }
}

TEST(Checkerboard, DefaultCornersInDocumentedOrder) {
  const Checkerboard board = load_default_checkerboard();
  ASSERT_EQ(board.num_corners(), 9);
  auto expect = [&](int id, double x_mm, double y_mm) {
    const Eigen::Vector3d p = board.corner_in_feet(id);
    EXPECT_NEAR(p.x(), x_mm * 1e-3, 1e-12) << id;
    EXPECT_NEAR(p.y(), y_mm * 1e-3, 1e-12) << id;
    EXPECT_NEAR(p.z(), 0.0, 1e-12) << id;
  };
  expect(0, 700, 100);
  expect(1, 700, 0);
  expect(2, 700, -100);
  expect(4, 600, 0);
  expect(8, 500, -100);
  EXPECT_THROW(board.corner_in_feet(9), std::out_of_range);
  Checkerboard turned = board;
  turned.yaw_rad = M_PI / 2;
  EXPECT_NEAR(turned.corner_in_feet(0).x(), 0.5, 1e-12);  // (700, 100) turned 90 deg about (600, 0)
  EXPECT_NEAR(turned.corner_in_feet(0).y(), 0.1, 1e-12);
}

}  // namespace
}  // namespace naoloop::camera
