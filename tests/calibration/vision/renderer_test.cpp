// Renderer: board geometry, exact projection, exact pixel coverage, determinism, YUV422, occlusion.
#include "calibration/vision/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/view_sampler.h"
#include "calibration/vision/yuv422.h"
#include "platform/util/input_error.h"

namespace nv = naoloop::vision;

namespace {

nv::Checkerboard default_board() { return naoloop::camera::load_default_checkerboard(); }

nv::CameraIntrinsics camera(int w, int h) {
  return naoloop::camera::load_camera(naoloop::camera::default_camera_path(), "bottom").scaled_to(w, h);
}

// A typical calibration view: camera 0.48 m up, 0.6 m behind the board centre, rolled.
nv::BoardPose typical_pose(double roll_rad = 0.1) {
  return nv::pose_from_placement(nv::look_at({0.02, 0.01, 0.48}, {0.6, 0.0, 0.0}, roll_rad));
}

}  // namespace

TEST(Board, DefaultFileCornerIdsFollowTheBoardFile) {
  const nv::Checkerboard b = default_board();
  EXPECT_EQ(b.pattern(), (nv::PatternSize{3, 3}));
  const auto c = nv::inner_corners_m(b);
  ASSERT_EQ(c.size(), 9u);
  // id 0 = (700, 100), id 1 = (700, 0), id 2 = (700, -100), ..., id 8 = (500, -100) mm.
  EXPECT_NEAR(c[0].x, 0.7, 1e-12);
  EXPECT_NEAR(c[0].y, 0.1, 1e-12);
  EXPECT_NEAR(c[1].y, 0.0, 1e-12);
  EXPECT_NEAR(c[2].y, -0.1, 1e-12);
  EXPECT_NEAR(c[8].x, 0.5, 1e-12);
  EXPECT_NEAR(c[8].y, -0.1, 1e-12);
  const cv::Point2d cell = nv::feet_to_cell(b, c[4].x, c[4].y);
  EXPECT_NEAR(cell.x, 2.0, 1e-12);
  EXPECT_NEAR(cell.y, 2.0, 1e-12);
  // The far-left square has colour_a.
  EXPECT_EQ(&b.square_colour(0, 0), &b.colour_a);
}

TEST(Board, BadFilesAreRejectedWithTheFieldNamed) {
  const std::string path = ::testing::TempDir() + "bad_board.yaml";
  {
    std::ofstream f(path);
    f << "squares_x: 4\nsquare_size_mm: 100\ncenter_x_mm: 600\ncenter_y_mm: 0\n";
  }
  try {
    naoloop::camera::load_checkerboard(path);
    FAIL() << "no exception";
  } catch (const naoloop::util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("squares_y"), std::string::npos) << e.what();
  }
  EXPECT_THROW(naoloop::camera::load_checkerboard("/nonexistent/board.yaml"), naoloop::util::InputError);
}

TEST(Board, PatternSizeParsing) {
  EXPECT_EQ(nv::parse_pattern_size("3x3"), (nv::PatternSize{3, 3}));
  EXPECT_EQ(nv::parse_pattern_size("9x6"), (nv::PatternSize{9, 6}));
  for (const char* bad : {"", "3", "3x", "x3", "0x3", "1x5", "3x-1", "axb", "3x3x3", "65x3", " 3x3"}) {
    EXPECT_THROW(nv::parse_pattern_size(bad), std::invalid_argument) << bad;
  }
}

TEST(Camera, ProjectionMatchesOpenCV) {
  nv::CameraIntrinsics cam = camera(640, 480);
  cam.distortion = {0.05, -0.08, 0.001, -0.0015, 0.01};
  const nv::BoardPose pose = typical_pose(0.3);
  const auto pts = nv::inner_corners_m(default_board());
  std::vector<cv::Point2d> ref;
  cv::projectPoints(pts, pose.rvec, pose.tvec, nv::camera_matrix(cam), nv::distortion_mat(cam), ref);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const cv::Point2d p = nv::project(cam, pose.to_camera(pts[k]));
    EXPECT_NEAR(p.x, ref[k].x, 1e-9);
    EXPECT_NEAR(p.y, ref[k].y, 1e-9);
    cv::Point2d xy;
    ASSERT_TRUE(nv::undistort(cam, p, &xy));
    const cv::Point2d back = nv::distort_normalised(cam, xy);
    EXPECT_NEAR(back.x, p.x, 1e-9);
    EXPECT_NEAR(back.y, p.y, 1e-9);
  }
}

TEST(Renderer, TrueCornersAreOpenCVsProjectionInIdOrder) {
  for (const auto& [w, h] : {std::pair{320, 240}, {640, 480}, {1280, 960}}) {
    const nv::CameraIntrinsics cam = camera(w, h);
    const nv::BoardRenderer r(default_board(), cam);
    const nv::BoardPose pose = typical_pose();
    const nv::RenderedFrame f = r.render(pose, nv::RenderSettings(), 1);
    ASSERT_EQ(f.bgr.size(), cv::Size(w, h));
    ASSERT_EQ(f.bgr.type(), CV_8UC3);
    std::vector<cv::Point2d> ref;
    cv::projectPoints(nv::inner_corners_m(default_board()), pose.rvec, pose.tvec, nv::camera_matrix(cam),
                      nv::distortion_mat(cam), ref);
    ASSERT_EQ(f.corners_px.size(), 9u);
    for (std::size_t k = 0; k < 9; ++k) {
      EXPECT_NEAR(f.corners_px[k].x, ref[k].x, 1e-9);
      EXPECT_NEAR(f.corners_px[k].y, ref[k].y, 1e-9);
    }
    EXPECT_TRUE(f.all_corners_visible());
    // Seen from the feet side: id 0 (far left) is up and left of id 8 (near right).
    EXPECT_LT(f.corners_px[0].y, f.corners_px[8].y);
    EXPECT_LT(f.corners_px[0].x, f.corners_px[2].x);
  }
}

// Every pixel is the exact area integral: with a white / black board on black carpet and a linear
// ideal render, the image sum is the projected area of the white squares. That area is computed
// independently from the densely sampled projected square outlines (shoelace formula).
TEST(Renderer, PixelCoverageIsExactArea) {
  nv::Checkerboard b = default_board();
  b.colour_a = {255, 255, 255};
  b.colour_b = {0, 0, 0};
  b.carpet = {0, 0, 0};
  nv::CameraIntrinsics cam = camera(640, 480);
  const nv::BoardRenderer r(b, cam);
  const nv::BoardPose pose = typical_pose(0.35);
  nv::RenderSettings s = nv::RenderSettings::ideal();
  s.background = {0, 0, 0};
  const nv::RenderedFrame f = r.render(pose, s, 0);
  cv::Mat g;
  cv::cvtColor(f.bgr, g, cv::COLOR_BGR2GRAY);
  const double rendered = cv::sum(g)[0] / 255.0;
  double expected = 0.0;
  for (int ia = 0; ia < b.squares_x; ++ia) {
    for (int ib = 0; ib < b.squares_y; ++ib) {
      if ((ia + ib) % 2 != 0) continue;
      std::vector<cv::Point2d> outline;
      const int n = 400;
      for (int side = 0; side < 4; ++side) {
        for (int k = 0; k < n; ++k) {
          const double t = static_cast<double>(k) / n;
          const double a = side == 0 ? ia + t : side == 1 ? ia + 1.0 : side == 2 ? ia + 1.0 - t : ia;
          const double bb = side == 0 ? ib : side == 1 ? ib + t : side == 2 ? ib + 1.0 : ib + 1.0 - t;
          outline.push_back(nv::project(cam, pose.to_camera(nv::cell_to_feet_m(b, a, bb))));
        }
      }
      double area = 0.0;
      for (std::size_t k = 0; k < outline.size(); ++k) {
        const auto& p = outline[k];
        const auto& q = outline[(k + 1) % outline.size()];
        area += p.x * q.y - p.y * q.x;
      }
      expected += 0.5 * std::abs(area);
    }
  }
  // 8-bit rounding of the edge pixels is the only loss: well under a pixel of area in total.
  EXPECT_NEAR(rendered, expected, 1.0) << "expected area " << expected;
  EXPECT_GT(expected, 1000.0);
}

TEST(Renderer, SameSeedSameImageOtherSeedOtherNoise) {
  const nv::BoardRenderer r(default_board(), camera(320, 240));
  const nv::RenderedFrame a = r.render(typical_pose(), nv::RenderSettings(), 42);
  const nv::RenderedFrame b = r.render(typical_pose(), nv::RenderSettings(), 42);
  const nv::RenderedFrame c = r.render(typical_pose(), nv::RenderSettings(), 43);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.bgr, c.bgr, cv::NORM_L1), 0.0);
}

TEST(Renderer, ColoursAreOrangeAndBlueOnGreen) {
  const nv::Checkerboard b = default_board();
  const nv::BoardRenderer r(b, camera(640, 480));
  const nv::BoardPose pose = typical_pose(0.0);
  const nv::RenderedFrame f = r.render(pose, nv::RenderSettings::ideal(), 0);
  const auto pixel_at_cell = [&](double a, double bb) {
    const cv::Point2d p = nv::project(r.camera(), pose.to_camera(nv::cell_to_feet_m(b, a, bb)));
    return f.bgr.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
  };
  const cv::Vec3b orange = pixel_at_cell(0.5, 0.5), blue = pixel_at_cell(0.5, 1.5),
                  green = pixel_at_cell(-1.0, 2.0);
  EXPECT_GT(orange[2], orange[0] + 100);  // red over blue
  EXPECT_GT(blue[0], blue[2] + 100);
  EXPECT_GT(green[1], green[2] + 50);
  EXPECT_NEAR(orange[2], 245, 2);
}

TEST(Renderer, ClippedAndOccludedCornersAreNotVisible) {
  const nv::BoardRenderer r(default_board(), camera(640, 480));
  // Turning away from the board: part of it leaves the image, corner by corner.
  bool partly = false;
  for (double yaw = 0.2; yaw < 1.0 && !partly; yaw += 0.02) {
    nv::CameraPlacement pl = nv::look_at({0.0, 0.0, 0.48}, {0.6, 0.0, 0.0}, 0.0);
    pl.yaw_rad -= yaw;
    const nv::RenderedFrame clipped = r.render(nv::pose_from_placement(pl), nv::RenderSettings::ideal(), 0);
    for (std::size_t k = 0; k < clipped.corners_px.size(); ++k) {
      const cv::Point2d& p = clipped.corners_px[k];
      EXPECT_EQ(clipped.corner_visible[k], p.x >= 0 && p.y >= 0 && p.x <= 639 && p.y <= 479);
    }
    partly = clipped.visible_count() > 0 && !clipped.all_corners_visible();
  }
  EXPECT_TRUE(partly);

  nv::RenderSettings s = nv::RenderSettings::ideal();
  const nv::BoardPose pose = typical_pose();
  const cv::Point2d c4 = r.project_corners(pose)[4];
  s.occluders.push_back(
      {{c4 + cv::Point2d(-8, -8), c4 + cv::Point2d(8, -8), c4 + cv::Point2d(8, 8), c4 + cv::Point2d(-8, 8)},
       {90, 90, 90}});
  const nv::RenderedFrame occluded = r.render(pose, s, 0);
  EXPECT_FALSE(occluded.corner_visible[4]);
  EXPECT_EQ(occluded.visible_count(), 8);
  const cv::Vec3b px = occluded.bgr.at<cv::Vec3b>(static_cast<int>(c4.y), static_cast<int>(c4.x));
  EXPECT_EQ(px, cv::Vec3b(90, 90, 90));
}

TEST(Renderer, RejectsACameraBelowTheGround) {
  const nv::BoardRenderer r(default_board(), camera(320, 240));
  const nv::BoardPose below = nv::pose_from_placement(nv::look_at({0.0, 0.0, -0.3}, {0.6, 0.0, 0.0}, 0.0));
  EXPECT_THROW(r.render(below, nv::RenderSettings(), 0), std::invalid_argument);
}

TEST(Renderer, SettingsFileLoadsAndBadValuesAreRejected) {
  const nv::RenderSettings s = nv::load_render_settings(nv::default_render_settings_path());
  EXPECT_TRUE(s.yuv422);
  EXPECT_DOUBLE_EQ(s.gamma, 2.2);
  nv::RenderSettings bad;
  bad.vignetting = {0.5, 0.2};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Yuv422, RoundTripKeepsColoursAndRejectsOddWidths) {
  cv::Mat bgr(24, 32, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(bgr, bgr, cv::Size(0, 0), 3.0);  // smooth colours: chroma subsampling loses little
  const cv::Mat yuyv = nv::bgr_to_yuyv(bgr);
  ASSERT_EQ(yuyv.type(), CV_8UC2);
  const cv::Mat back = nv::yuyv_to_bgr(yuyv);
  cv::Mat diff;
  cv::absdiff(back, bgr, diff);
  EXPECT_LT(cv::mean(diff)[0], 2.0);
  // Grey stays grey, and Y is the luminance.
  const cv::Mat grey(2, 2, CV_8UC3, cv::Scalar(100, 100, 100));
  const cv::Mat gy = nv::bgr_to_yuyv(grey);
  EXPECT_EQ(gy.at<cv::Vec2b>(0, 0), cv::Vec2b(100, 128));
  EXPECT_EQ(nv::yuyv_to_bgr(gy).at<cv::Vec3b>(1, 1), cv::Vec3b(100, 100, 100));
  EXPECT_THROW(nv::bgr_to_yuyv(cv::Mat(4, 5, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(nv::yuyv_to_bgr(cv::Mat(4, 4, CV_8UC3)), std::invalid_argument);
}

TEST(ViewSampler, ViewsShowTheWholeBoard) {
  const nv::Checkerboard b = default_board();
  const nv::CameraIntrinsics cam = camera(640, 480);
  std::mt19937_64 rng(9);
  for (int i = 0; i < 20; ++i) {
    nv::CameraPlacement pl;
    const auto pose = nv::sample_calibration_view(rng, b, cam, {}, &pl);
    ASSERT_TRUE(pose.has_value());
    EXPECT_NEAR(pose->camera_centre_feet().z, pl.position_m.z, 1e-9);
    EXPECT_GE(pl.position_m.z, 0.45);
    EXPECT_LE(pl.position_m.z, 0.50);
    for (const auto& p : nv::inner_corners_m(b)) {
      const cv::Point2d px = nv::project(cam, pose->to_camera(p));
      EXPECT_TRUE(px.x > 0 && px.y > 0 && px.x < 639 && px.y < 479);
    }
  }
}
