#include "walk_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace naoloop::cli {
namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(220, 220, 220);
const cv::Scalar kMark(150, 150, 150);
constexpr int kLeft = 80, kRight = 20, kTop = 30, kBottom = 30;

std::string fmt(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), std::abs(value) >= 10 ? "%.0f" : "%.2f", value);
  return text;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = kInk) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_time_series(const std::vector<PlotPanel>& panels, const std::vector<PlotMark>& marks,
                         int width_px, int panel_height_px) {
  const int height_px = static_cast<int>(panels.size()) * panel_height_px;
  cv::Mat img(std::max(height_px, 1), width_px, CV_8UC3, kWhite);
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (const auto& panel : panels) {
    for (const auto& s : panel.series) {
      for (double t : s.t_s) {
        t_min = std::min(t_min, t);
        t_max = std::max(t_max, t);
      }
    }
  }
  if (!(t_max > t_min)) {
    t_min = 0;
    t_max = 1;
  }
  const int plot_w = width_px - kLeft - kRight;
  auto x_of = [&](double t) {
    return kLeft + static_cast<int>(std::lround((t - t_min) / (t_max - t_min) * plot_w));
  };
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& panel = panels[p];
    const int y0 = static_cast<int>(p) * panel_height_px + kTop;
    const int plot_h = panel_height_px - kTop - kBottom;
    double v_min = std::numeric_limits<double>::infinity(), v_max = -v_min;
    for (const auto& s : panel.series) {
      for (double v : s.value) {
        if (!std::isfinite(v)) continue;
        v_min = std::min(v_min, v);
        v_max = std::max(v_max, v);
      }
    }
    if (!(v_max > v_min)) {
      v_min = std::isfinite(v_min) ? v_min - 1 : -1;
      v_max = v_min + 2;
    }
    const double pad = 0.05 * (v_max - v_min);
    v_min -= pad;
    v_max += pad;
    auto y_of = [&](double v) {
      return y0 + plot_h - static_cast<int>(std::lround((v - v_min) / (v_max - v_min) * plot_h));
    };
    cv::rectangle(img, {kLeft, y0}, {kLeft + plot_w, y0 + plot_h}, kInk, 1);
    for (int g = 0; g <= 4; ++g) {
      const double v = v_min + (v_max - v_min) * g / 4.0;
      cv::line(img, {kLeft + 1, y_of(v)}, {kLeft + plot_w - 1, y_of(v)}, kGrid, 1);
      text(img, fmt(v), {8, y_of(v) + 5}, 0.4);
    }
    if (v_min < 0 && v_max > 0) cv::line(img, {kLeft + 1, y_of(0)}, {kLeft + plot_w - 1, y_of(0)}, kMark, 1);
    for (int g = 0; g <= 10; ++g) {
      const double t = t_min + (t_max - t_min) * g / 10.0;
      text(img, fmt(t), {x_of(t) - 10, y0 + plot_h + 18}, 0.4);
    }
    for (const auto& m : marks) {
      if (m.t_s < t_min || m.t_s > t_max) continue;
      cv::line(img, {x_of(m.t_s), y0 + 1}, {x_of(m.t_s), y0 + plot_h - 1}, kMark, 1);
      text(img, m.label, {x_of(m.t_s) + 4, y0 + 14}, 0.4, kMark);
    }
    text(img, panel.title, {kLeft, y0 - 10}, 0.5);
    text(img, panel.x_label, {8, y0 + plot_h + 18}, 0.4);
    int legend_x = kLeft + plot_w - 10;
    for (auto it = panel.series.rbegin(); it != panel.series.rend(); ++it) {
      int baseline = 0;
      legend_x -= cv::getTextSize(it->name, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width + 30;
      cv::line(img, {legend_x, y0 - 14}, {legend_x + 20, y0 - 14}, it->colour, 2);
      text(img, it->name, {legend_x + 24, y0 - 10}, 0.45, it->colour);
    }
    for (const auto& s : panel.series) {
      std::vector<cv::Point> points;
      for (std::size_t i = 0; i < s.t_s.size() && i < s.value.size(); ++i) {
        if (std::isfinite(s.value[i])) points.emplace_back(x_of(s.t_s[i]), y_of(s.value[i]));
      }
      if (points.size() >= 2) cv::polylines(img, points, false, s.colour, 1, cv::LINE_AA);
    }
  }
  return img;
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write the plot " + path);
}

}  // namespace naoloop::cli
