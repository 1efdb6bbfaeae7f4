#include "calibration/report/wear_plot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "platform/plot/plot.h"
#include "platform/util/format.h"

namespace naoloop::report {
namespace {

using plot::text;

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr int kWidth = 900, kHeight = 520, kLeft = 70, kRight = 190, kTop = 40, kBottom = 50;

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
  const plot::Axis x_axis{static_cast<double>(v_min), static_cast<double>(v_max), x0 + 20.0, x1 - 20.0};
  const plot::Axis y_axis{0.0, y_max, static_cast<double>(y0), static_cast<double>(y1)};
  auto px = [&](double version) { return static_cast<int>(x_axis.to_px(version)); };
  auto py = [&](double deg) { return static_cast<int>(y_axis.to_px(deg)); };
  for (double deg : plot::nice_ticks(0.0, y_max, 5)) {
    cv::line(img, {x0 - 4, py(deg)}, {x0, py(deg)}, {0, 0, 0}, 1);
    const std::string label = util::format_fixed(deg, 2);
    text(img, label, {x0 - 8 - plot::text_width(label, 0.4), py(deg) + 4}, 0.4);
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
  std::vector<plot::LegendEntry> legend;
  for (const auto& [joint, points] : history.joints) {
    const cv::Scalar c = plot::palette(i);
    cv::Point previous(-1, -1);
    for (const auto& p : points) {
      const cv::Point at(px(p.version), py(p.play_rad * kDeg));
      cv::line(img, {at.x, py((p.play_rad - p.stddev_rad) * kDeg)},
               {at.x, py((p.play_rad + p.stddev_rad) * kDeg)}, c, 1);
      cv::circle(img, at, 3, c, cv::FILLED, cv::LINE_AA);
      if (previous.x >= 0) cv::line(img, previous, at, c, 1, cv::LINE_AA);
      previous = at;
    }
    legend.push_back({joint, c});
    ++i;
  }
  plot::draw_legend(img, legend, {x1 + 12, kTop + 12}, 0.42);
  return img;
}

void write_wear_plot(const std::string& path, const offsets::WearHistory& history, double threshold_rad) {
  plot::write_png(path, draw_wear_history(history, threshold_rad));
}

}  // namespace naoloop::report
