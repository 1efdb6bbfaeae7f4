#include "platform/plot/time_series.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "platform/plot/plot.h"

namespace naoloop::plot {
namespace {

constexpr int kLeft = 80, kRight = 20, kTop = 30, kBottom = 30;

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
    const Frame f = make_frame({kLeft, y0, plot_w, plot_h}, t_min, t_max, v_min - pad, v_max + pad);
    draw_frame(img, f);
    if (f.y.lo < 0 && f.y.hi > 0) {
      cv::line(img, {kLeft + 1, f.y.to_px_int(0)}, {kLeft + plot_w - 1, f.y.to_px_int(0)}, kMark, 1);
    }
    for (const auto& m : marks) {
      if (m.t_s < t_min || m.t_s > t_max) continue;
      const int x = f.x.to_px_int(m.t_s);
      cv::line(img, {x, y0 + 1}, {x, y0 + plot_h - 1}, kMark, 1);
      text(img, m.label, {x + 4, y0 + 14}, 0.4, kMark);
    }
    text(img, panel.title, {kLeft, y0 - 10}, 0.5);
    text(img, panel.x_label, {8, y0 + plot_h + 18}, 0.4);
    std::vector<LegendEntry> legend;
    for (const auto& s : panel.series) legend.push_back({s.name, s.colour});
    draw_legend_row(img, legend, kLeft + plot_w - 10, y0 - 10);
    for (const auto& s : panel.series) {
      std::vector<cv::Point> points;
      for (std::size_t i = 0; i < s.t_s.size() && i < s.value.size(); ++i) {
        if (std::isfinite(s.value[i]))
          points.emplace_back(f.x.to_px_int(s.t_s[i]), f.y.to_px_int(s.value[i]));
      }
      if (points.size() >= 2) cv::polylines(img, points, false, s.colour, 1, cv::LINE_AA);
    }
  }
  return img;
}

}  // namespace naoloop::plot
