// Time series: stacked panels sharing the x axis, each with its own y range, a legend and marks
// (vertical lines with labels for events such as "walk" or "fell"). The demo-walk figure, the
// stability benchmark's traces and `naoloop bag plot` draw with it.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace naoloop::plot {

struct PlotSeries {
  std::string name;
  cv::Scalar colour;  // BGR
  std::vector<double> t_s;
  std::vector<double> value;  // NaN: a gap
};

struct PlotPanel {
  std::string title;  // with the unit, e.g. "torso angle (deg)"
  std::vector<PlotSeries> series;
  std::string x_label = "time (s)";  // under the panel's x axis (t_s need not be a time)
};

struct PlotMark {
  double t_s;
  std::string label;
};

// Panels top to bottom; each panel's y range covers its data.
cv::Mat draw_time_series(const std::vector<PlotPanel>& panels, const std::vector<PlotMark>& marks,
                         int width_px = 1200, int panel_height_px = 260);

}  // namespace naoloop::plot
