#include "platform/plot/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <system_error>

namespace naoloop::plot {
namespace {

constexpr int kShift = 4;
constexpr double kSub = 1 << kShift;

}  // namespace

cv::Scalar palette(std::size_t i) {
  static const cv::Scalar kColours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                                        {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                                        {34, 189, 188},  {207, 190, 23}, {0, 0, 0},       {120, 200, 120},
                                        {200, 120, 200}};
  return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))];
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour,
          int thickness) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

int text_width(const std::string& s, double scale) {
  int baseline = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
}

cv::Point sub_px(double x, double y) {
  return {static_cast<int>(std::lround(x * kSub)), static_cast<int>(std::lround(y * kSub))};
}

void line(cv::Mat& img, double x0, double y0, double x1, double y1, const cv::Scalar& colour, int thickness) {
  cv::line(img, sub_px(x0, y0), sub_px(x1, y1), colour, thickness, cv::LINE_AA, kShift);
}

void circle(cv::Mat& img, double x, double y, double radius, const cv::Scalar& colour, int thickness) {
  cv::circle(img, sub_px(x, y), static_cast<int>(std::lround(radius * kSub)), colour, thickness, cv::LINE_AA,
             kShift);
}

void disc(cv::Mat& img, double x, double y, double radius, const cv::Scalar& colour) {
  circle(img, x, y, radius, colour, cv::FILLED);
}

void cross(cv::Mat& img, double x, double y, double half, const cv::Scalar& colour, int thickness) {
  line(img, x - half, y, x + half, y, colour, thickness);
  line(img, x, y - half, x, y + half, colour, thickness);
}

void bar(cv::Mat& img, double x0, double x1, double y_top, double y_base, const cv::Scalar& colour) {
  cv::rectangle(img, sub_px(x0, y_top), sub_px(x1, y_base), colour, cv::FILLED, cv::LINE_8, kShift);
}

double nice_ceiling(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= value * (1 - 1e-12)) return m * decade;
  }
  return 10 * decade;
}

double nice_step(double lo, double hi, int max_ticks) {
  const double span = hi - lo;
  if (!(span > 0) || max_ticks < 1) return 1.0;
  return nice_ceiling(span / max_ticks);
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return ticks;
  const double step = nice_step(lo, hi, max_ticks);
  const double eps = step * 1e-9;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);  // no "-0"
  }
  return ticks;
}

int Axis::to_px_int(double value) const { return static_cast<int>(std::lround(to_px(value))); }

std::string default_tick_format(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), std::abs(value) >= 10 ? "%.0f" : "%.2f", value);
  return text;
}

Frame make_frame(cv::Rect area, double x_lo, double x_hi, double y_lo, double y_hi) {
  Frame f;
  f.area = area;
  f.x = {x_lo, x_hi, static_cast<double>(area.x), static_cast<double>(area.x + area.width)};
  f.y = {y_lo, y_hi, static_cast<double>(area.y + area.height), static_cast<double>(area.y)};
  f.x_ticks = nice_ticks(x_lo, x_hi, 10);
  f.y_ticks = nice_ticks(y_lo, y_hi, 5);
  return f;
}

void draw_frame(cv::Mat& img, const Frame& f) {
  const int left = f.area.x, right = f.area.x + f.area.width;
  const int top = f.area.y, bottom = f.area.y + f.area.height;
  for (double v : f.y_ticks) {
    const int y = f.y.to_px_int(v);
    cv::line(img, {left + 1, y}, {right - 1, y}, kGrid, 1);
    const std::string label = f.y_format(v);
    text(img, label, {left - 6 - text_width(label, f.label_scale), y + 4}, f.label_scale);
  }
  for (double v : f.x_ticks) {
    const int x = f.x.to_px_int(v);
    const std::string label = f.x_format(v);
    text(img, label, {x - text_width(label, f.label_scale) / 2, bottom + 18}, f.label_scale);
  }
  cv::rectangle(img, {left, top}, {right, bottom}, kInk, 1);
}

namespace {

void symbol(cv::Mat& img, const LegendEntry& e, int x, int y_mid) {
  switch (e.symbol) {
    case LegendEntry::Symbol::kLine:
      cv::line(img, {x, y_mid}, {x + 20, y_mid}, e.colour, 2, cv::LINE_AA);
      break;
    case LegendEntry::Symbol::kBox:
      cv::rectangle(img, {x + 4, y_mid - 5}, {x + 16, y_mid + 5}, e.colour, cv::FILLED);
      break;
    case LegendEntry::Symbol::kDot:
      cv::circle(img, {x + 10, y_mid}, 4, e.colour, cv::FILLED, cv::LINE_AA);
      break;
  }
}

}  // namespace

void draw_legend(cv::Mat& img, const std::vector<LegendEntry>& entries, cv::Point at, double scale,
                 int row_px) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = at.y + static_cast<int>(i) * row_px;
    symbol(img, entries[i], at.x, y);
    text(img, entries[i].name, {at.x + 26, y + 5}, scale);
  }
}

void draw_legend_row(cv::Mat& img, const std::vector<LegendEntry>& entries, int right_x, int y,
                     double scale) {
  int x = right_x;
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    x -= text_width(it->name, scale) + 30;
    symbol(img, *it, x, y - 4);
    text(img, it->name, {x + 24, y}, scale, it->colour);
  }
}

void write_png(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> png;
  bool encoded = false;
  try {
    encoded = !image.empty() && cv::imencode(".png", image, png);
  } catch (const cv::Exception&) {
    encoded = false;
  }
  if (!encoded) throw std::runtime_error("cannot encode " + path + " as PNG");
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + path);
    }
  }
  std::error_code error;
  std::filesystem::rename(tmp, path, error);
  if (error) {
    std::filesystem::remove(tmp, error);
    throw std::runtime_error("cannot write " + path + ": " + error.message());
  }
}

}  // namespace naoloop::plot
