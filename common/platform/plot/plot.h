// The project's plotting library: every picture it draws (calibration report, wear history, team
// field and benchmark, walk and stability traces, `naoloop bag plot`) is made of these pieces and
// written by write_png. OpenCV images (CV_8UC3, BGR colours), pixel coordinates with y down.
//
// Pieces: text and its width; sub-pixel lines, circles and crosses; "nice" ticks (1, 2, 5 times a
// power of ten); a linear axis mapping values to pixels; a plot frame with grid and tick labels; a
// legend; bars. Time series panels are in time_series.h, the SPL field in spl_field.h.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace naoloop::plot {

inline const cv::Scalar kWhite(255, 255, 255);
inline const cv::Scalar kInk(40, 40, 40);
inline const cv::Scalar kGrid(220, 220, 220);
inline const cv::Scalar kMark(150, 150, 150);

// The i-th colour of the series palette (Tableau 10 and more, BGR); wraps around.
cv::Scalar palette(std::size_t i);

// Hershey simplex text with its baseline at `at`.
void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = kInk, int thickness = 1);
int text_width(const std::string& s, double scale = 0.45);

// Anti-aliased shapes at sub-pixel positions (OpenCV's shift of 4 bits: 1/16 px).
cv::Point sub_px(double x, double y);
void line(cv::Mat& img, double x0, double y0, double x1, double y1, const cv::Scalar& colour,
          int thickness = 1);
void circle(cv::Mat& img, double x, double y, double radius, const cv::Scalar& colour, int thickness = 1);
void disc(cv::Mat& img, double x, double y, double radius, const cv::Scalar& colour);
void cross(cv::Mat& img, double x, double y, double half, const cv::Scalar& colour, int thickness = 1);
// A filled bar from x0 to x1 between the pixel rows y_top and y_base.
void bar(cv::Mat& img, double x0, double x1, double y_top, double y_base, const cv::Scalar& colour);

// The smallest of 1, 2, 5 times a power of ten that is at least `value` (> 0).
double nice_ceiling(double value);
// The tick step of 1, 2 or 5 times a power of ten that puts at most `max_ticks` + 1 ticks on [lo, hi].
double nice_step(double lo, double hi, int max_ticks);
// The multiples of nice_step(lo, hi, max_ticks) within [lo, hi] (both ends included when on a step).
std::vector<double> nice_ticks(double lo, double hi, int max_ticks = 5);

// A linear map of the values [lo, hi] to the pixels [px_lo, px_hi] (px_hi < px_lo for a y axis).
struct Axis {
  double lo = 0.0, hi = 1.0;
  double px_lo = 0.0, px_hi = 1.0;
  double to_px(double value) const { return px_lo + (value - lo) / (hi - lo) * (px_hi - px_lo); }
  int to_px_int(double value) const;  // rounded
};

using TickFormat = std::function<std::string(double)>;
std::string default_tick_format(double value);  // "%.0f" from 10 on, "%.2f" below (as the walk plot)

// A plot's frame: the rectangle, grid lines at the ticks and their labels left of and under it.
struct Frame {
  cv::Rect area;  // the plot rectangle in pixels
  Axis x, y;      // mapping into `area`
  std::vector<double> x_ticks, y_ticks;
  TickFormat x_format = default_tick_format, y_format = default_tick_format;
  double label_scale = 0.4;
};
Frame make_frame(cv::Rect area, double x_lo, double x_hi, double y_lo, double y_hi);  // nice ticks on both
void draw_frame(cv::Mat& img, const Frame& f);

// A legend row by row from `at` (the top left of the first symbol).
struct LegendEntry {
  enum class Symbol { kLine, kBox, kDot };
  std::string name;
  cv::Scalar colour;
  Symbol symbol = Symbol::kLine;
};
void draw_legend(cv::Mat& img, const std::vector<LegendEntry>& entries, cv::Point at, double scale = 0.45,
                 int row_px = 18);
// The same entries in one row ending at `right_x` (symbol then name, right aligned).
void draw_legend_row(cv::Mat& img, const std::vector<LegendEntry>& entries, int right_x, int y,
                     double scale = 0.45);

// PNG-encodes `image` and writes it (to a temporary file renamed over `path`, so a reader never
// sees half a picture). Throws std::runtime_error naming the file.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace naoloop::plot
