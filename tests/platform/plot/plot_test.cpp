// The plotting library: ticks, axis mapping, the pieces drawn, and the PNG it writes.
#include "platform/plot/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "platform/plot/spl_field.h"
#include "platform/plot/time_series.h"

namespace naoloop::plot {
namespace {

TEST(NiceTicks, AreOneTwoOrFiveTimesAPowerOfTenWithinTheRange) {
  const auto tenths = nice_ticks(0.0, 1.0, 5);
  ASSERT_EQ(tenths.size(), 6u);
  for (std::size_t i = 0; i < tenths.size(); ++i) EXPECT_NEAR(tenths[i], 0.2 * static_cast<double>(i), 1e-12);
  const auto ticks = nice_ticks(-3.7, 12.2, 5);
  ASSERT_FALSE(ticks.empty());
  EXPECT_GE(ticks.front(), -3.7);
  EXPECT_LE(ticks.back(), 12.2);
  EXPECT_DOUBLE_EQ(ticks[1] - ticks[0], 5.0);
  EXPECT_LE(ticks.size(), 6u);
  for (double t : nice_ticks(-1.0, 1.0, 4)) EXPECT_FALSE(std::signbit(t) && t == 0.0) << "no -0";
  EXPECT_TRUE(nice_ticks(1.0, 1.0, 5).empty());
  EXPECT_TRUE(nice_ticks(0.0, NAN, 5).empty());
}

TEST(NiceTicks, CeilingIsTheNextNiceNumber) {
  EXPECT_DOUBLE_EQ(nice_ceiling(0.3), 0.5);
  EXPECT_DOUBLE_EQ(nice_ceiling(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(1.01), 2.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(7.0), 10.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(0.0021), 0.005);
}

TEST(Axis, MapsValuesLinearlyOntoPixelsEitherWay) {
  const Axis x{0.0, 10.0, 100.0, 300.0};
  EXPECT_DOUBLE_EQ(x.to_px(0.0), 100.0);
  EXPECT_DOUBLE_EQ(x.to_px(5.0), 200.0);
  EXPECT_EQ(x.to_px_int(10.0), 300);
  const Axis y{-1.0, 1.0, 200.0, 0.0};  // y grows upwards on the page
  EXPECT_DOUBLE_EQ(y.to_px(1.0), 0.0);
  EXPECT_DOUBLE_EQ(y.to_px(0.0), 100.0);
  const Frame f = make_frame({50, 20, 400, 200}, 0.0, 4.0, 0.0, 1.0);
  EXPECT_EQ(f.x.to_px_int(0.0), 50);
  EXPECT_EQ(f.x.to_px_int(4.0), 450);
  EXPECT_EQ(f.y.to_px_int(0.0), 220);
  EXPECT_EQ(f.y.to_px_int(1.0), 20);
}

TEST(Plot, DrawsFramesLegendsAndSeriesAndWritesADecodablePng) {
  PlotPanel panel{"angle (deg)", {}};
  PlotSeries s{"roll", cv::Scalar(230, 60, 0), {}, {}};
  for (int i = 0; i <= 100; ++i) {
    s.t_s.push_back(i * 0.01);
    s.value.push_back(std::sin(i * 0.1));
  }
  panel.series.push_back(s);
  const cv::Mat img = draw_time_series({panel, panel}, {{0.5, "walk"}}, 640, 240);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 480);
  cv::Mat series_pixels;
  cv::inRange(img, cv::Scalar(200, 40, 0), cv::Scalar(255, 90, 30), series_pixels);
  EXPECT_GT(cv::countNonZero(series_pixels), 500);  // both panels' lines and legends

  const std::string path = (std::filesystem::temp_directory_path() / "naoloop_plot_test.png").string();
  write_png(path, img);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);  // PNG is lossless
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::remove(path.c_str());
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", img), std::runtime_error);
  EXPECT_THROW(write_png(path, cv::Mat()), std::runtime_error);
}

TEST(SplField, IsDrawnToScaleWithLinesOnGrass) {
  const FieldFrame f{FieldDimensions{}, 80.0, 52};
  const cv::Mat img = draw_spl_field(f);
  EXPECT_EQ(img.cols, static_cast<int>(std::lround((9.0 + 1.4) * 80)));
  EXPECT_EQ(img.rows, 52 + static_cast<int>(std::lround((6.0 + 1.4) * 80)));
  EXPECT_EQ(f.px(0, 0), cv::Point(img.cols / 2, 52 + (img.rows - 52) / 2));
  const cv::Vec3b centre_line = img.at<cv::Vec3b>(f.px(0, 2.0));
  EXPECT_EQ(centre_line, cv::Vec3b(255, 255, 255));
  const cv::Vec3b grass = img.at<cv::Vec3b>(f.px(2.0, 2.0));
  EXPECT_EQ(grass, cv::Vec3b(60, 140, 40));
}

}  // namespace
}  // namespace naoloop::plot
