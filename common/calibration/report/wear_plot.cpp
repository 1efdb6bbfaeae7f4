#include "calibration/report/wear_plot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "calibration/offsets/robot_offsets.h"

namespace naoloop::report {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr int kWidth = 900, kHeight = 520, kLeft = 70, kRight = 190, kTop = 40, kBottom = 50;

cv::Scalar colour_of(std::size_t i) {
  static const cv::Scalar kColours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                                        {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                                        {34, 189, 188},  {207, 190, 23}, {0, 0, 0},       {120, 200, 120},
                                        {200, 120, 200}};
  return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))];
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = {0, 0, 0}) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_wear_history(const offsets::WearHistory& history, double threshold_rad) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  std::uint32_t v_min = UINT32_MAX, v_max = 0;
  double y_max = threshold_rad * kDeg * 1.2;
  for (const auto& [joint, points] : history.joints) {
    for (const auto& p : points) {
      v_min = std::min(v_min, p.version);
      v_max = std::max(v_max, p.version);
      y_max = std::max(y_max, (p.play_rad + p.stddev_rad) * kDeg * 1.1);
    }
  }
  text(img, "joint play of " + history.robot_id + " per offsets version (deg, +-1 std)", {kLeft, 25}, 0.55);
  const int x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
  cv::rectangle(img, {x0, y1}, {x1, y0}, {0, 0, 0}, 1);
  if (history.joints.empty()) {
    text(img, "no version with measured backlash", {x0 + 20, (y0 + y1) / 2});
    return img;
  }
  if (v_max == v_min) ++v_max;
  auto px = [&](double version) {
    return static_cast<int>(x0 + 20 +
                            (x1 - x0 - 40) * (version - v_min) / static_cast<double>(v_max - v_min));
  };
  auto py = [&](double deg) { return static_cast<int>(y0 - (y0 - y1) * deg / y_max); };
  for (int k = 0; k <= 4; ++k) {
    const double deg = y_max * k / 4.0;
    cv::line(img, {x0 - 4, py(deg)}, {x0, py(deg)}, {0, 0, 0}, 1);
    char label[32];
    std::snprintf(label, sizeof(label), "%.2f", deg);
    text(img, label, {x0 - 50, py(deg) + 4}, 0.4);
  }
  for (std::uint32_t v = v_min; v <= v_max; ++v) {
    text(img, "v" + std::to_string(v), {px(v) - 8, y0 + 18}, 0.4);
    if (v_max - v_min > 20) v += (v_max - v_min) / 10;
  }
  text(img, "offsets version", {(x0 + x1) / 2 - 50, y0 + 40}, 0.45);
  for (int x = x0; x < x1; x += 12) {
    cv::line(img, {x, py(threshold_rad * kDeg)}, {std::min(x + 6, x1), py(threshold_rad * kDeg)}, {0, 0, 220},
             1);
  }
  text(img, "worn", {x1 - 40, py(threshold_rad * kDeg) - 5}, 0.4, {0, 0, 220});
  std::size_t i = 0;
  for (const auto& [joint, points] : history.joints) {
    const cv::Scalar c = colour_of(i);
    cv::Point previous(-1, -1);
    for (const auto& p : points) {
      const cv::Point at(px(p.version), py(p.play_rad * kDeg));
      cv::line(img, {at.x, py((p.play_rad - p.stddev_rad) * kDeg)},
               {at.x, py((p.play_rad + p.stddev_rad) * kDeg)}, c, 1);
      cv::circle(img, at, 3, c, cv::FILLED, cv::LINE_AA);
      if (previous.x >= 0) cv::line(img, previous, at, c, 1, cv::LINE_AA);
      previous = at;
    }
    cv::line(img, {x1 + 12, kTop + 12 + 18 * static_cast<int>(i)},
             {x1 + 32, kTop + 12 + 18 * static_cast<int>(i)}, c, 2);
    text(img, joint, {x1 + 38, kTop + 16 + 18 * static_cast<int>(i)}, 0.42);
    ++i;
  }
  return img;
}

void write_wear_plot(const std::string& path, const offsets::WearHistory& history, double threshold_rad) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", draw_wear_history(history, threshold_rad), png))
    throw std::runtime_error("cannot encode the wear plot as PNG");
  offsets::write_atomically(path, std::string(png.begin(), png.end()));
}

}  // namespace naoloop::report
