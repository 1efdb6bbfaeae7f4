// The colour classes of a field image: green carpet, white (lines, posts, ball, robots), dark (the
// ball's patches), with thresholds that follow the frame's exposure: the carpet's brightness is the
// median luma of the green pixels on a sparse grid, white is brighter than it by a share of what is
// left to saturation, dark is below a share of it (detector_settings.h, ColourSettings).
//
// Luma Y = (77 R + 150 G + 29 B) / 256 (BT.601); green: G > max(R, B) + green_margin_dn; white:
// Y > white threshold and max - min channel <= white_max_chroma_dn. A far line is thinner than a
// pixel: its pixels mix white with green, so the scanlines take Y above the lower line threshold.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "localization/field_features/detector_settings.h"

namespace naoloop::field_features {

enum ColourClass : std::uint8_t { kOther = 0, kGreen = 1, kWhite = 2, kDark = 3 };

struct ColourImage {
  cv::Mat classes;  // CV_8U, ColourClass per pixel
  cv::Mat luma;     // CV_8U
  int carpet_luma = 0;
  int white_threshold = 0;
  int line_threshold = 0;     // a thin line's luma: its pixels only partly white (line_share)
  bool carpet_found = false;  // enough green pixels to estimate the carpet from
};

// bgr: CV_8UC3. Rows above `first_row` are left kOther (above the horizon).
ColourImage classify_colours(const cv::Mat& bgr, int first_row, const ColourSettings& settings);

}  // namespace naoloop::field_features
