#include "calibration/report/report_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>

#include "platform/plot/plot.h"
#include "platform/util/format.h"

namespace naoloop::report {
namespace {

using plot::circle;
using plot::cross;
using plot::kInk;
using plot::kWhite;
using plot::text;
using plot::text_width;

const cv::Scalar kGrid(215, 215, 215);
const cv::Scalar kTopColour(0, 140, 255);  // orange

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

cv::Mat draw_sample_image(const cv::Mat& image, const SampleFigure& f) {
  const int w = std::max(f.width_px, 2);
  const int h = std::max(f.height_px, 2);
  cv::Mat base;
  if (image.empty()) {
    base = cv::Mat(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
  } else {
    if (image.channels() == 1) {
      cv::cvtColor(image, base, cv::COLOR_GRAY2BGR);
    } else if (image.channels() == 4) {
      cv::cvtColor(image, base, cv::COLOR_BGRA2BGR);
    } else {
      base = image.clone();
    }
    if (base.depth() != CV_8U) base.convertTo(base, CV_8U);
    if (base.cols != w || base.rows != h) cv::resize(base, base, cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  }
  const int scale = drawing_scale(w);
  if (scale != 1) cv::resize(base, base, cv::Size(w * scale, h * scale), 0, 0, cv::INTER_LINEAR);
  // Pixel centre u of the image is at (u + 0.5) * scale - 0.5 of the drawing.
  auto x_of = [&](double u) { return (u + 0.5) * scale - 0.5; };
  if (image.empty()) {
    const std::string missing = "image missing: corners on a grey canvas";
    text(base, missing, {std::max(4, (base.cols - text_width(missing, 0.6)) / 2), base.rows / 2}, 0.6, kWhite,
         1);
  }
  int before_outside = 0;
  for (const CornerFigure& c : f.corners) {
    const double du = x_of(c.detected_px.x()), dv = x_of(c.detected_px.y());
    if (finite(c.before_px)) {
      const double bu = x_of(c.before_px.x()), bv = x_of(c.before_px.y());
      if (bu < 0 || bv < 0 || bu > base.cols - 1 || bv > base.rows - 1) ++before_outside;
      // Far-off predictions would draw lines thousands of pixels long: clip them to the canvas.
      cv::Point2d a(du, dv), b(bu, bv);
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const double limit = 2.0 * (base.cols + base.rows);
      if (len > limit) b = a + (b - a) * (limit / len);
      plot::line(base, a.x, a.y, b.x, b.y, kBeforeColour);
      circle(base, bu, bv, 8.0, kWhite, 3);  // a white halo keeps the marks visible on any colour
      circle(base, bu, bv, 8.0, kBeforeColour, 1);
    } else {
      ++before_outside;
    }
    if (finite(c.after_px)) {
      circle(base, x_of(c.after_px.x()), x_of(c.after_px.y()), 5.5, kWhite, 3);
      circle(base, x_of(c.after_px.x()), x_of(c.after_px.y()), 5.5, kAfterColour, 1);
    }
    cross(base, du, dv, 3.5, kWhite, 3);
    cross(base, du, dv, 3.5, kDetectedColour, 1);
  }

  const int strip = kLegendStripPx;
  cv::Mat out(base.rows + strip, base.cols, CV_8UC3, kWhite);
  base.copyTo(out(cv::Rect(0, 0, base.cols, base.rows)));
  const int y1 = base.rows + 18, y2 = base.rows + 38;
  std::string head = f.id + "  " + f.camera + " camera  " + std::to_string(f.width_px) + "x" +
                     std::to_string(f.height_px) + "  " + std::to_string(f.corners.size()) + " corners";
  if (scale != 1) head += "  (drawn x" + std::to_string(scale) + ")";
  if (image.empty()) head += "  IMAGE MISSING";
  text(out, head, {6, y1});
  int x = 12;
  cross(out, x, y2 - 5, 5.0, kDetectedColour, 2);
  text(out, "detected", {x + 10, y2});
  x += 20 + text_width("detected") + 14;
  circle(out, x, y2 - 5, 6.0, kBeforeColour, 2);
  std::string before = "before: rms " + util::format_fixed_or_na(f.rms_before_px, 2) + " px";
  if (before_outside > 0) before += " (" + std::to_string(before_outside) + " off the image)";
  text(out, before, {x + 10, y2});
  x += 20 + text_width(before) + 14;
  circle(out, x, y2 - 5, 4.0, kAfterColour, 2);
  text(out, "after: rms " + util::format_fixed_or_na(f.rms_after_px, 2) + " px", {x + 10, y2});
  return out;
}

cv::Mat draw_rms_chart(const ReportFigures& figures) {
  const int n = static_cast<int>(figures.samples.size());
  const int left = 64, right = 16, top = 40, bottom = 48;
  const int slot = n > 40 ? 16 : 30;
  const int width = std::max(560, left + right + slot * std::max(n, 1));
  const int height = 320;
  cv::Mat img(height, width, CV_8UC3, kWhite);
  const int plot_w = width - left - right, plot_h = height - top - bottom;
  text(img, "rms reprojection error per sample (px, log scale)", {left, 18}, 0.5);
  plot::draw_legend_row(img,
                        {{"before", kBeforeColour, plot::LegendEntry::Symbol::kBox},
                         {"after", kAfterColour, plot::LegendEntry::Symbol::kBox}},
                        width - right, 34);

  double lo = INFINITY, hi = 0;
  for (const SampleFigure& s : figures.samples) {
    for (double v : {s.rms_before_px, s.rms_after_px}) {
      if (std::isfinite(v) && v > 0) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!(hi > 0)) {
    lo = 0.1;
    hi = 1.0;
  }
  double log_lo = std::floor(std::log10(std::max(lo, 1e-3)));
  double log_hi = std::ceil(std::log10(hi));
  if (log_hi <= log_lo) log_hi = log_lo + 1;
  auto y_of = [&](double v) {
    const double l = std::clamp(std::log10(std::max(v, 1e-12)), log_lo, log_hi);
    return top + plot_h - (l - log_lo) / (log_hi - log_lo) * plot_h;
  };
  for (int d = static_cast<int>(log_lo); d <= static_cast<int>(log_hi); ++d) {
    const double v = std::pow(10.0, d);
    const int y = static_cast<int>(std::lround(y_of(v)));
    cv::line(img, {left, y}, {left + plot_w, y}, kGrid, 1);
    const std::string label = d < 0 ? util::format_fixed_or_na(v, -d) : util::format_fixed_or_na(v, 0);
    text(img, label, {left - 8 - text_width(label, 0.4), y + 4}, 0.4);
  }
  cv::line(img, {left, top}, {left, top + plot_h}, kInk, 1);
  cv::line(img, {left, top + plot_h}, {left + plot_w, top + plot_h}, kInk, 1);
  const double step = static_cast<double>(plot_w) / std::max(n, 1);
  const int label_every = std::max(1, static_cast<int>(std::ceil(34.0 / step)));
  for (int i = 0; i < n; ++i) {
    const SampleFigure& s = figures.samples[i];
    const double x0 = left + i * step;
    const double bar = std::max(2.0, step * 0.36);
    const double base_y = top + plot_h;
    if (std::isfinite(s.rms_before_px)) {
      plot::bar(img, x0 + step * 0.12, x0 + step * 0.12 + bar, y_of(s.rms_before_px), base_y, kBeforeColour);
    }
    if (std::isfinite(s.rms_after_px)) {
      plot::bar(img, x0 + step * 0.52, x0 + step * 0.52 + bar, y_of(s.rms_after_px), base_y, kAfterColour);
    }
    if (i % label_every == 0) {
      const int tw = text_width(s.id, 0.35);
      text(img, s.id, {static_cast<int>(x0 + step / 2 - tw / 2.0), top + plot_h + 16}, 0.35);
      text(img, s.camera == "top" ? "T" : "B", {static_cast<int>(x0 + step / 2 - 3), top + plot_h + 30},
           0.35);
    }
  }
  text(img, "sample (T: top camera, B: bottom camera)", {left, height - 6}, 0.4);
  return img;
}

cv::Mat draw_residual_scatter(const ReportFigures& figures) {
  const int size = 440, margin_left = 56, margin_top = 40, plot = 350;
  cv::Mat img(size + 10, size, CV_8UC3, kWhite);
  text(img, "corner residuals after calibration", {margin_left, 16}, 0.5);
  text(img, "(predicted - detected, px)", {margin_left, 33}, 0.4);
  double extent = 0;
  for (const SampleFigure& s : figures.samples) {
    for (const CornerFigure& c : s.corners) {
      if (!finite(c.after_px)) continue;
      const Eigen::Vector2d r = c.after_px - c.detected_px;
      extent = std::max({extent, std::abs(r.x()), std::abs(r.y())});
    }
  }
  const double range = plot::nice_ceiling(extent > 0 ? extent * 1.05 : 1.0);
  const double cx = margin_left + plot / 2.0, cy = margin_top + plot / 2.0;
  auto px = [&](double v) { return v / range * (plot / 2.0); };
  for (double g : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const double x = cx + px(g * range), y = cy - px(g * range);
    plot::line(img, x, margin_top, x, margin_top + plot, g == 0 ? kInk : kGrid);
    plot::line(img, margin_left, y, margin_left + plot, y, g == 0 ? kInk : kGrid);
    const std::string label = util::format_fixed_or_na(g * range, range < 1 ? 2 : 1);
    text(img, label, {static_cast<int>(x - text_width(label, 0.35) / 2.0), margin_top + plot + 16}, 0.35);
    text(img, label, {margin_left - 6 - text_width(label, 0.35), static_cast<int>(y + 4)}, 0.35);
  }
  text(img, "du", {margin_left + plot - 18, margin_top + plot + 32}, 0.4);
  text(img, "dv", {8, margin_top + 12}, 0.4);
  if (std::isfinite(figures.rms_after_px) && figures.rms_after_px > 0) {
    circle(img, cx, cy, px(figures.rms_after_px), cv::Scalar(150, 150, 150), 1);
  }
  int top_n = 0, bottom_n = 0;
  for (const SampleFigure& s : figures.samples) {
    const bool top_camera = s.camera == "top";
    for (const CornerFigure& c : s.corners) {
      if (!finite(c.after_px)) continue;
      const Eigen::Vector2d r = c.after_px - c.detected_px;
      // Image v grows downwards; the plot's dv grows upwards like a mathematical y axis.
      plot::disc(img, cx + px(r.x()), cy - px(r.y()), 2.2, top_camera ? kTopColour : kAfterColour);
      ++(top_camera ? top_n : bottom_n);
    }
  }
  const int ly = margin_top + plot + 38;
  cv::circle(img, {margin_left + 6, ly - 4}, 4, kTopColour, cv::FILLED, cv::LINE_AA);
  text(img, "top camera (" + std::to_string(top_n) + ")", {margin_left + 14, ly}, 0.4);
  cv::circle(img, {margin_left + 156, ly - 4}, 4, kAfterColour, cv::FILLED, cv::LINE_AA);
  text(img, "bottom camera (" + std::to_string(bottom_n) + ")", {margin_left + 164, ly}, 0.4);
  text(img, "circle: rms " + util::format_fixed_or_na(figures.rms_after_px, 3) + " px",
       {margin_left + 200, margin_top - 6 + 0}, 0.35, cv::Scalar(110, 110, 110));
  return img;
}

}  // namespace naoloop::report
