// Marker detector against rendered truth, on partial boards, under roll, on real photographs, and
// with bad inputs.
#include "calibration/vision/detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/renderer.h"
#include "calibration/vision/view_sampler.h"

namespace nv = naoloop::vision;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

nv::Checkerboard default_board() { return naoloop::camera::load_default_checkerboard(); }

nv::CameraIntrinsics camera(const std::string& which, int w, int h) {
  return naoloop::camera::load_camera(naoloop::camera::default_camera_path(), which).scaled_to(w, h);
}

nv::MarkerDetector board_detector(const nv::Checkerboard& b) {
  return nv::MarkerDetector(b.pattern(), nv::detector_settings_for(b));
}

struct Errors {
  double rms = 0.0, max = 0.0;
};

Errors errors(const std::vector<cv::Point2d>& found, const std::vector<cv::Point2d>& truth) {
  Errors e;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double d = cv::norm(found[k] - truth[k]);
    e.rms += d * d;
    e.max = std::max(e.max, d);
  }
  e.rms = std::sqrt(e.rms / static_cast<double>(truth.size()));
  return e;
}

// Detection rate and corner RMS over seeded calibration views at one resolution, both cameras.
void expect_accurate(int w, int h, int views, double max_rms, const nv::RenderSettings& settings,
                     const nv::Checkerboard& board) {
  const nv::MarkerDetector det = board_detector(board);
  std::mt19937_64 rng(static_cast<std::uint64_t>(w) * 31 + 7);
  double sq = 0.0, worst = 0.0;
  int found = 0, n = 0;
  for (const std::string cam_name : {"top", "bottom"}) {
    const nv::BoardRenderer r(board, camera(cam_name, w, h));
    for (int i = 0; i < views; ++i) {
      const auto pose = nv::sample_calibration_view(rng, board, r.camera());
      ASSERT_TRUE(pose.has_value());
      const nv::RenderedFrame f = r.render(*pose, settings, static_cast<std::uint64_t>(100 + i));
      const nv::Detection d = det.detect(f.bgr);
      ++n;
      if (!d.found) {
        ADD_FAILURE() << w << "x" << h << " " << cam_name << " view " << i << " not found: " << d.reason;
        continue;
      }
      ++found;
      const Errors e = errors(d.corners, f.corners_px);
      EXPECT_LT(e.max, 0.25) << w << "x" << h << " view " << i;
      sq += e.rms * e.rms;
      worst = std::max(worst, e.max);
      EXPECT_GT(d.quality, 0.0);
      EXPECT_LE(d.quality, 1.0);
    }
  }
  ASSERT_GT(found, 0);
  const double rms = std::sqrt(sq / found);
  EXPECT_LE(rms, max_rms) << w << "x" << h << ": rms " << rms << " px, worst " << worst << " px";
  EXPECT_EQ(found, n);
}

}  // namespace

TEST(Detector, FindsAnIdealRenderAtTheTrueCorners) {
  const nv::Checkerboard b = default_board();
  const nv::BoardRenderer r(b, camera("bottom", 640, 480));
  const nv::BoardPose pose = nv::pose_from_placement(nv::look_at({0.0, 0.02, 0.47}, {0.6, 0.0, 0.0}, 0.15));
  const nv::RenderedFrame f = r.render(pose, nv::RenderSettings::ideal(), 0);
  const nv::Detection d = board_detector(b).detect(f.bgr);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.projection, "colour");
  const Errors e = errors(d.corners, f.corners_px);
  EXPECT_LT(e.max, 0.03);
  EXPECT_LT(e.rms, 0.015);
}

TEST(Detector, AccurateOnRealisticRenders320) {
  expect_accurate(320, 240, 8, 0.05, nv::RenderSettings(), default_board());
}
TEST(Detector, AccurateOnRealisticRenders640) {
  expect_accurate(640, 480, 8, 0.05, nv::RenderSettings(), default_board());
}
TEST(Detector, AccurateOnRealisticRenders1280) {
  expect_accurate(1280, 960, 4, 0.05, nv::RenderSettings(), default_board());
}

TEST(Detector, FindsAFadedDimBoardAt320) {
  nv::RenderSettings s;
  s.saturation = {0.3, 0.4};
  s.exposure = {0.45, 0.6};
  s.read_noise_dn = {2.0, 3.0};
  expect_accurate(320, 240, 8, 0.06, s, default_board());
}

// Orange and blue of equal luminance: a grayscale detector sees a flat grey board, the colour
// projection still separates the squares.
TEST(Detector, ColourProjectionFindsABoardInvisibleInGrey) {
  nv::Checkerboard b = default_board();
  b.colour_a = {200, 100, 40};
  b.colour_b = {70, 125, 255};
  const nv::BoardRenderer r(b, camera("bottom", 320, 240));
  const nv::BoardPose pose = nv::pose_from_placement(nv::look_at({0.0, 0.0, 0.48}, {0.6, 0.0, 0.0}, -0.2));
  nv::RenderSettings s;
  s.exposure = {1.0, 1.0};
  s.saturation = {1.0, 1.0};
  s.white_balance_jitter = 0.0;
  s.gamma = 1.0;
  const nv::RenderedFrame f = r.render(pose, s, 5);
  cv::Mat grey;
  cv::cvtColor(f.bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> sb;
  EXPECT_FALSE(cv::findChessboardCornersSB(grey, cv::Size(3, 3), sb, cv::CALIB_CB_NORMALIZE_IMAGE));
  nv::DetectorSettings luminance_only;
  EXPECT_FALSE(nv::MarkerDetector(b.pattern(), luminance_only).detect(f.bgr).found);
  const nv::Detection d = board_detector(b).detect(f.bgr);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_LT(errors(d.corners, f.corners_px).max, 0.15);
}

TEST(Detector, OrderIsStableUnderRoll) {
  const nv::Checkerboard b = default_board();
  const nv::MarkerDetector det = board_detector(b);
  const nv::BoardRenderer r(b, camera("bottom", 640, 480));
  for (int roll_deg = -45; roll_deg <= 45; roll_deg += 5) {
    const nv::BoardPose pose =
        nv::pose_from_placement(nv::look_at({0.05, 0.0, 0.48}, {0.6, 0.0, 0.0}, roll_deg * kDeg));
    const nv::RenderedFrame f =
        r.render(pose, nv::RenderSettings(), static_cast<std::uint64_t>(roll_deg + 100));
    const nv::Detection d = det.detect(f.bgr);
    ASSERT_TRUE(d.found) << "roll " << roll_deg << ": " << d.reason;
    EXPECT_LT(errors(d.corners, f.corners_px).max, 0.2) << "roll " << roll_deg << " deg: ids out of order";
  }
}

TEST(Detector, WithoutColoursASquarePatternFollowsImageUp) {
  nv::Checkerboard b = default_board();
  b.colour_a = {20, 20, 20};
  b.colour_b = {235, 235, 235};
  const nv::MarkerDetector det(b.pattern(), nv::DetectorSettings{});  // no colours
  const nv::BoardRenderer r(b, camera("bottom", 640, 480));
  for (int roll_deg : {-30, -10, 0, 10, 30}) {
    const nv::BoardPose pose =
        nv::pose_from_placement(nv::look_at({0.0, 0.0, 0.48}, {0.6, 0.0, 0.0}, roll_deg * kDeg));
    const nv::RenderedFrame f = r.render(pose, nv::RenderSettings(), 3);
    const nv::Detection d = det.detect(f.bgr);
    ASSERT_TRUE(d.found) << d.reason;
    EXPECT_LT(errors(d.corners, f.corners_px).max, 0.2) << "roll " << roll_deg;
  }
  // Near 45 deg the order cannot be told from image-up alone.
  const nv::BoardPose pose =
      nv::pose_from_placement(nv::look_at({0.0, 0.0, 0.48}, {0.6, 0.0, 0.0}, 46 * kDeg));
  const nv::Detection d = det.detect(r.render(pose, nv::RenderSettings(), 3).bgr);
  if (d.found) {
    EXPECT_LT(errors(d.corners, r.project_corners(pose)).max, 0.2);
  } else {
    EXPECT_NE(d.reason.find("orientation"), std::string::npos) << d.reason;
  }
}

TEST(Detector, OccludedCornerIsNotFound) {
  const nv::Checkerboard b = default_board();
  const nv::BoardRenderer r(b, camera("bottom", 640, 480));
  const nv::BoardPose pose = nv::pose_from_placement(nv::look_at({0.0, 0.0, 0.48}, {0.6, 0.0, 0.0}, 0.1));
  const auto truth = r.project_corners(pose);
  for (int id : {0, 4, 7}) {
    nv::RenderSettings s;
    const cv::Point2d c = truth[static_cast<std::size_t>(id)] + cv::Point2d(3, 2);
    s.occluders.push_back({{c + cv::Point2d(-15, -10), c + cv::Point2d(12, -14), c + cv::Point2d(16, 9),
                            c + cv::Point2d(-9, 13)},
                           {230, 230, 230}});
    const nv::RenderedFrame f = r.render(pose, s, 1);
    ASSERT_FALSE(f.corner_visible[static_cast<std::size_t>(id)]);
    const nv::Detection d = board_detector(b).detect(f.bgr);
    EXPECT_FALSE(d.found) << "corner " << id << " hidden but found";
    EXPECT_TRUE(d.corners.empty());
    EXPECT_FALSE(d.reason.empty());
  }
}

// Random occluders near or over the board: a frame is either not found or right to a tenth of a pixel.
TEST(Detector, OccludersNeverGiveWrongCorners) {
  const nv::Checkerboard b = default_board();
  const nv::MarkerDetector det = board_detector(b);
  const nv::BoardRenderer r(b, camera("bottom", 320, 240));
  nv::RenderSettings s;
  s.random_occluder_probability = 1.0;
  std::mt19937_64 rng(77);
  int found = 0, hidden = 0;
  for (int i = 0; i < 60; ++i) {
    const auto pose = nv::sample_calibration_view(rng, b, r.camera());
    const nv::RenderedFrame f = r.render(*pose, s, static_cast<std::uint64_t>(i));
    const nv::Detection d = det.detect(f.bgr);
    if (!f.all_corners_visible()) {
      ++hidden;
      EXPECT_FALSE(d.found) << "view " << i << ": a hidden corner was reported";
    } else if (d.found) {
      ++found;
      EXPECT_LT(errors(d.corners, f.corners_px).max, 0.25) << "view " << i;
    }
  }
  EXPECT_GT(hidden, 10);
}

TEST(Detector, BoardClippedByTheImageBorderIsNotFound) {
  const nv::Checkerboard b = default_board();
  const nv::BoardRenderer r(b, camera("bottom", 640, 480));
  int tried = 0;
  for (double yaw_deg = 12.0; yaw_deg <= 44.0; yaw_deg += 2.0) {
    for (double sign : {-1.0, 1.0}) {
      nv::CameraPlacement pl = nv::look_at({0.0, 0.0, 0.48}, {0.6, 0.0, 0.0}, 0.0);
      pl.yaw_rad += sign * yaw_deg * kDeg;
      const nv::BoardPose pose = nv::pose_from_placement(pl);
      const nv::RenderedFrame f = r.render(pose, nv::RenderSettings(), 2);
      if (f.all_corners_visible()) continue;  // only boards with corners outside the image
      ++tried;
      const nv::Detection d = board_detector(b).detect(f.bgr);
      EXPECT_FALSE(d.found) << "yaw " << sign * yaw_deg << ": clipped board found";
    }
  }
  EXPECT_GE(tried, 6);
}

TEST(Detector, BoardBiggerThanThePatternIsNotFound) {
  nv::Checkerboard big = default_board();
  big.squares_x = 6;
  big.squares_y = 6;
  big.square_size_m = 0.070;
  const nv::BoardRenderer r(big, camera("bottom", 640, 480));
  const nv::BoardPose pose = nv::pose_from_placement(nv::look_at({0.0, 0.0, 0.48}, {0.6, 0.0, 0.0}, 0.1));
  const nv::RenderedFrame f = r.render(pose, nv::RenderSettings(), 4);
  ASSERT_TRUE(f.all_corners_visible());
  const nv::Detection d = nv::MarkerDetector({3, 3}, nv::detector_settings_for(big)).detect(f.bgr);
  EXPECT_FALSE(d.found);
  // The same image with the board's true pattern is found.
  const nv::Detection whole = nv::MarkerDetector(big.pattern(), nv::detector_settings_for(big)).detect(f.bgr);
  ASSERT_TRUE(whole.found) << whole.reason;
  EXPECT_LT(errors(whole.corners, f.corners_px).max, 0.2);
}

TEST(Detector, NothingInAnEmptyOrNoisyImage) {
  const nv::MarkerDetector det = board_detector(default_board());
  cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(50, 140, 40));
  EXPECT_FALSE(det.detect(flat).found);
  cv::Mat noise(240, 320, CV_8UC3);
  cv::RNG(1).fill(noise, cv::RNG::UNIFORM, 0, 256);
  EXPECT_FALSE(det.detect(noise).found);
}

TEST(Detector, BadInputsAreRejected) {
  const nv::MarkerDetector det({3, 3});
  try {
    det.detect(cv::Mat());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
  }
  EXPECT_THROW(det.detect(cv::Mat(100, 100, CV_16UC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(det.detect(cv::Mat(100, 100, CV_8UC4, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(det.detect(cv::Mat(8, 8, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(nv::MarkerDetector({1, 3}), std::invalid_argument);
  nv::DetectorSettings bad;
  bad.max_misfit = -1.0;
  EXPECT_THROW(nv::MarkerDetector({3, 3}, bad), std::invalid_argument);
}

TEST(Detector, SettingsFileMatchesTheBuiltInDefaults) {
  const nv::DetectorSettings d;
  const nv::DetectorSettings f = nv::load_detector_settings(nv::default_detector_settings_path());
  EXPECT_DOUBLE_EQ(f.min_contrast, d.min_contrast);
  EXPECT_DOUBLE_EQ(f.max_misfit, d.max_misfit);
  EXPECT_DOUBLE_EQ(f.misfit_ratio, d.misfit_ratio);
  EXPECT_DOUBLE_EQ(f.refine_blur_px, d.refine_blur_px);
  EXPECT_EQ(f.max_seeds, d.max_seeds);
}

// OpenCV's sample photographs (Debian package opencv-doc): 9x6 inner corners, grey JPEG.
TEST(Detector, RealPhotographs) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
  if (!std::filesystem::exists(dir + "left01.jpg"))
    GTEST_SKIP() << "install opencv-doc for " << dir << "left*.jpg";
  const nv::MarkerDetector det({9, 6});
  int images = 0, found = 0;
  for (int i = 1; i <= 14; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "left%02d.jpg", i);
    const cv::Mat img = cv::imread(dir + name, cv::IMREAD_COLOR);
    if (img.empty()) continue;
    ++images;
    const nv::Detection d = det.detect(img);
    cv::Mat grey;
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> ref;
    ASSERT_TRUE(cv::findChessboardCorners(grey, cv::Size(9, 6), ref)) << name;
    cv::cornerSubPix(grey, ref, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-3));
    if (!d.found) {
      ADD_FAILURE() << name << " not found: " << d.reason;
      continue;
    }
    ++found;
    ASSERT_EQ(d.corners.size(), 54u);
    // Same corners as OpenCV's (which orders them its own way) ...
    double worst = 0.0;
    for (const auto& p : d.corners) {
      double best = 1e18;
      for (const auto& q : ref) best = std::min(best, cv::norm(p - cv::Point2d(q)));
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 0.5) << name;
    // ... and the square diagonally inside corner 0 is a dark one (the 9x6 board's order rule).
    const cv::Point2d sq = 0.25 * (d.corners[0] + d.corners[1] + d.corners[9] + d.corners[10]);
    const cv::Point2d other = 0.25 * (d.corners[43] + d.corners[44] + d.corners[52] + d.corners[53]);
    EXPECT_LT(grey.at<uchar>(cv::Point(sq)), grey.at<uchar>(cv::Point(other))) << name;
  }
  EXPECT_GE(images, 13);
  EXPECT_EQ(found, images);
}
