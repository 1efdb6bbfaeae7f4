// The wear plot of `naoloop offsets history ID --plot F.png`: each joint's measured play per
// archived version (x: version, y: play in degrees, error bars of one std), the wear threshold as a
// dashed red line, one colour per joint with its name in the legend.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "calibration/offsets/wear_history.h"

namespace naoloop::report {

cv::Mat draw_wear_history(const offsets::WearHistory& history, double threshold_rad);
// Writes the plot as PNG atomically; throws std::runtime_error when it cannot.
void write_wear_plot(const std::string& path, const offsets::WearHistory& history, double threshold_rad);

}  // namespace naoloop::report
