// The report's figures as 8-bit BGR images (drawn with OpenCV; written as PNG by the report).
#pragma once

#include <opencv2/core.hpp>

#include "calibration/report/calibration_report.h"

namespace naoloop::report {

// Colours (BGR) used in the figures and named on the page.
inline const cv::Scalar kDetectedColour(0, 170, 0);  // green
inline const cv::Scalar kBeforeColour(0, 0, 230);    // red
inline const cv::Scalar kAfterColour(230, 60, 0);    // blue

// Annotated sample images are drawn `drawing_scale` times as large as the image, with a legend
// strip of kLegendStripPx below it.
inline constexpr int kLegendStripPx = 46;
inline int drawing_scale(int width_px) { return width_px < 640 ? 2 : 1; }

// The sample's image (BGR or grey; empty: a grey canvas of the sample's image size saying so) with
// the detected corners (green crosses), the corners predicted before (red circles, with a thin line
// from the detected corner) and after (blue circles), and a legend strip below. Images narrower
// than 640 px are drawn twice as large.
cv::Mat draw_sample_image(const cv::Mat& image, const SampleFigure& sample);

// Bar chart of each sample's rms reprojection error before (red) and after (blue), log scale.
cv::Mat draw_rms_chart(const ReportFigures& figures);

// Scatter of every corner's residual after calibration (predicted - detected, px), top camera in
// orange, bottom camera in blue, with a circle at the overall rms.
cv::Mat draw_residual_scatter(const ReportFigures& figures);

}  // namespace naoloop::report
