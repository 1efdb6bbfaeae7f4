// The calibration report on synthetic samples with rendered images: files, PNG sizes, the page's
// content, and the figures it shows (corners predicted after calibration are closer to the detected
// ones than before).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "calibration/core/calibrator.h"
#include "calibration/core/measurement_model.h"
#include "calibration/core/synthetic.h"
#include "calibration/report/calibration_report.h"
#include "calibration/report/report_plots.h"
#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/renderer.h"
#include "support/process_helpers.h"

namespace naoloop::report {
namespace {

using test::read_text;

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;
constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr std::size_t kMissingImage = 3;  // this sample's image is left out

struct Fixture {
  calibration::CalibrationSetup setup = calibration::CalibrationSetup::load_default();
  calibration::CalibrationSettings settings = calibration::CalibrationSettings::defaults();
  calibration::ParamVector truth{};
  calibration::SampleSet samples;
  calibration::CalibrationResult result;
  std::vector<cv::Mat> images;
};

// 20 synthetic samples of a robot with hidden offsets, solved, and each sample's camera image
// rendered from the true camera pose (the joint readings are noise-free, so the pose follows from
// the measured angles and the hidden offsets).
const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.truth = calibration::random_offsets(x.settings.enabled, 1.5 * kDeg, 11);
    calibration::SyntheticOptions options;
    options.hidden_offsets_rad = x.truth;
    options.pixel_noise_px = 0.2;
    options.inertial_noise_rad = 0.05 * kDeg;
    options.image_width_px = kWidth;
    options.image_height_px = kHeight;
    options.seed = 5;
    options.robot_id = "nao-report";
    x.samples = calibration::make_synthetic_samples(x.setup, x.settings.feet,
                                                    calibration::default_calibration_poses(), options);
    x.result = calibration::calibrate(x.setup, x.samples, x.settings);
    const calibration::MeasurementModel model(x.setup.model, x.settings.feet);
    const auto board = camera::load_checkerboard(camera::default_board_path());
    for (std::size_t i = 0; i < x.samples.samples.size(); ++i) {
      const auto& s = x.samples.samples[i];
      if (i == kMissingImage) {
        x.images.emplace_back();
        continue;
      }
      calibration::SampleKinematics k = calibration::sample_kinematics(s, s.id);
      k.camera = kinematics::camera_from_name(s.camera);
      const vision::BoardRenderer renderer(
          board, camera::load_camera(camera::default_camera_path(), s.camera).scaled_to(kWidth, kHeight));
      const kinematics::Transformd optical_in_feet = model.optical_in_feet(x.truth.data(), k);
      const auto pose =
          vision::BoardPose::from_optical_in_feet(optical_in_feet.rotation, optical_in_feet.translation);
      x.images.push_back(renderer.render(pose, vision::RenderSettings::ideal(), i).bgr);
    }
    return x;
  }();
  return f;
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naoloop-report-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReportTest, WritesThePageAndAFigurePerSample) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.result.verdict.accepted);
  ASSERT_GE(f.samples.samples.size(), 10u);
  ReportOptions options;
  options.feet = f.settings.feet;
  options.session_id = "20240101T000000";
  const calibration::ParamVector before{};
  const ReportFigures figures =
      write_calibration_report(dir_.string(), f.setup, f.samples, f.images, before, f.result, options);
  ASSERT_EQ(figures.samples.size(), f.samples.samples.size());
  EXPECT_EQ(figures.index_html, (dir_ / "index.html").string());
  ASSERT_TRUE(fs::exists(dir_ / "index.html"));
  for (const char* chart : {"rms_per_sample.png", "corner_residuals.png"}) {
    const cv::Mat png = cv::imread((dir_ / chart).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(png.empty()) << chart;
    EXPECT_GE(png.cols, 300) << chart;
    EXPECT_GE(png.rows, 200) << chart;
  }
  // No temporary file is left behind.
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }

  const std::string html = read_text(dir_ / "index.html");
  for (std::size_t i = 0; i < figures.samples.size(); ++i) {
    const SampleFigure& s = figures.samples[i];
    const cv::Mat png = cv::imread((dir_ / s.image_file).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(png.empty()) << s.image_file;
    EXPECT_EQ(png.cols, kWidth * drawing_scale(kWidth)) << s.image_file;
    EXPECT_EQ(png.rows, kHeight * drawing_scale(kWidth) + kLegendStripPx) << s.image_file;
    EXPECT_NE(html.find("src=\"" + s.image_file + "\""), std::string::npos) << s.image_file;
    EXPECT_NE(html.find(">" + s.id + "<"), std::string::npos) << s.id;
    EXPECT_EQ(s.image_missing, i == kMissingImage);
    // The image is in the figure: away from the marker (top-left block, the background above the
    // horizon or the carpet) the pixels are the rendered ones; the missing one is a grey canvas.
    const cv::Rect block(0, 0, 12, 12);
    const cv::Scalar drawn = cv::mean(png(block));
    const cv::Scalar expected = i == kMissingImage ? cv::Scalar(128, 128, 128) : cv::mean(f.images[i](block));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(drawn[c], expected[c], 3.0) << s.image_file << " channel " << c;
    // The detected corners are marked: at least one green-dominant pixel per corner.
    cv::Mat channels[3];
    cv::split(png, channels);
    cv::Mat green = (channels[1] > channels[0] + 60) & (channels[1] > channels[2] + 60);
    EXPECT_GE(cv::countNonZero(green), static_cast<int>(s.corners.size())) << s.image_file;
  }
  EXPECT_NE(html.find("image missing"), std::string::npos);
  for (int p = 0; p < calibration::kNumParams; ++p) {
    if (f.result.enabled[p]) {
      EXPECT_NE(html.find("<td>" + std::string(calibration::kParamNames[p]) + "</td>"), std::string::npos)
          << calibration::kParamNames[p];
    }
  }
  EXPECT_NE(html.find("accepted"), std::string::npos);
  EXPECT_NE(html.find("sigma deg"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // no external assets
}

TEST_F(ReportTest, CornersPredictedAfterCalibrationAreCloserToTheDetectedOnesThanBefore) {
  const Fixture& f = fixture();
  const calibration::ParamVector before{};
  const ReportFigures figures =
      write_calibration_report(dir_.string(), f.setup, f.samples, f.images, before, f.result, {});
  ASSERT_EQ(figures.samples.size(), f.result.samples.size());
  for (std::size_t i = 0; i < figures.samples.size(); ++i) {
    const SampleFigure& s = figures.samples[i];
    EXPECT_LT(s.rms_after_px, s.rms_before_px) << s.id;
    EXPECT_LT(s.rms_after_px, 1.0) << s.id;  // 0.2 px pixel noise
    // The same figure the solver reports for this sample.
    EXPECT_NEAR(s.rms_after_px, f.result.samples[i].rms_px, 1e-9) << s.id;
    for (const CornerFigure& c : s.corners) {
      EXPECT_LT((c.after_px - c.detected_px).norm(), 1.5) << s.id << " corner " << c.id;
      EXPECT_LT(c.ground_after_m, 0.05) << s.id << " corner " << c.id;
    }
  }
  EXPECT_NEAR(figures.rms_after_px, f.result.rms_px, 1e-9);
  EXPECT_GT(figures.rms_before_px, 5.0 * figures.rms_after_px);
  // With the hidden truth as "before", before fits as well as the estimate (both near the noise).
  const ReportFigures truth =
      compute_report_figures(f.setup, f.samples, f.truth, f.result.estimate_rad, f.settings.feet);
  EXPECT_LT(truth.rms_before_px, 0.5);
  EXPECT_NEAR(truth.rms_before_px, truth.rms_after_px, 0.1);
}

TEST_F(ReportTest, WithoutAnyImageTheReportStillWorksAndSaysSo) {
  const Fixture& f = fixture();
  ReportOptions options;
  options.ground = {{"top", 1.0, 0.02, 0.001}, {"top", 3.0, 0.2, 0.01}};
  options.truth_rad = f.truth;
  const ReportFigures figures = write_calibration_report(dir_.string(), f.setup, f.samples, {},
                                                         calibration::ParamVector{}, f.result, options);
  const std::string html = read_text(dir_ / "index.html");
  EXPECT_NE(html.find(std::to_string(f.samples.samples.size()) + " of " +
                      std::to_string(f.samples.samples.size()) + " samples have no stored image"),
            std::string::npos);
  EXPECT_NE(html.find("true deg"), std::string::npos);
  EXPECT_NE(html.find("error after mm"), std::string::npos);
  for (const SampleFigure& s : figures.samples) {
    EXPECT_TRUE(s.image_missing);
    const cv::Mat png = cv::imread((dir_ / s.image_file).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(png.empty());
    EXPECT_EQ(png.cols, kWidth);
  }
}

TEST_F(ReportTest, ARejectedResultShowsItsReasons) {
  const Fixture& f = fixture();
  calibration::CalibrationResult rejected = f.result;
  rejected.verdict.accepted = false;
  rejected.verdict.reasons = {"residual too high: corner RMS 2.000 px > 1.500 px"};
  write_calibration_report(dir_.string(), f.setup, f.samples, f.images, calibration::ParamVector{}, rejected,
                           {});
  const std::string html = read_text(dir_ / "index.html");
  EXPECT_NE(html.find("<b>rejected</b>"), std::string::npos);
  EXPECT_NE(html.find("<li>residual too high: corner RMS 2.000 px &gt; 1.500 px</li>"), std::string::npos);
}

TEST_F(ReportTest, AnUnwritableDirectoryIsAnError) {
  const Fixture& f = fixture();
  fs::create_directories(dir_);
  const fs::path file = dir_ / "a-file";
  std::ofstream(file) << "x";
  EXPECT_THROW(write_calibration_report(file.string(), f.setup, f.samples, f.images,
                                        calibration::ParamVector{}, f.result, {}),
               std::runtime_error);
}

TEST_F(ReportTest, SampleImagesLoadFromTheSamplesFilesImageField) {
  const Fixture& f = fixture();
  fs::create_directories(dir_ / "images");
  calibration::SampleSet set = f.samples;
  set.samples.resize(2);
  cv::imwrite((dir_ / "images" / "a.png").string(), f.images[0]);
  set.samples[0].image_path = "images/a.png";
  set.samples[1].image_path = "";
  const std::vector<cv::Mat> images = load_sample_images(set, dir_.string());
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0].cols, kWidth);
  EXPECT_TRUE(images[1].empty());
}

}  // namespace
}  // namespace naoloop::report
