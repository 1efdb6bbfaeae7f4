// The demo-walk figure: torso angles and foot heights against time, stacked panels sharing the time
// axis, written as PNG (OpenCV).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace naoloop::cli {

struct PlotSeries {
  std::string name;
  cv::Scalar colour;  // BGR
  std::vector<double> t_s;
  std::vector<double> value;
};

struct PlotPanel {
  std::string title;  // with the unit, e.g. "torso angle (deg)"
  std::vector<PlotSeries> series;
  std::string x_label = "time (s)";  // under the panel's x axis (t_s need not be a time)
};

// Panels top to bottom; each panel's y range covers its data. Marks (vertical lines with labels)
// show events such as "walk" or "fell".
struct PlotMark {
  double t_s;
  std::string label;
};
cv::Mat draw_time_series(const std::vector<PlotPanel>& panels, const std::vector<PlotMark>& marks,
                         int width_px = 1200, int panel_height_px = 260);

// Throws std::runtime_error naming the file if it cannot be written.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace naoloop::cli
