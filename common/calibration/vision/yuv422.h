// YUV422 (YUYV) images as the NAO cameras deliver them, and conversion to and from 8-bit BGR.
//
// Layout: CV_8UC2, one row per image row, pairs of pixels stored as Y0 U Y1 V (the pair shares U, V).
// Coefficients: BT.601 full range (JFIF): Y, U, V in 0..255 with U = V = 128 for grey.
// Encoding averages the chroma of each pixel pair. Decoding interpolates chroma linearly between pair
// centres (pair k is centred at column 2k + 0.5), so the chroma image is not shifted by half a pixel.
#pragma once

#include <opencv2/core.hpp>

namespace naoloop::vision {

// bgr: CV_8UC3 with an even width. Throws std::invalid_argument otherwise.
cv::Mat bgr_to_yuyv(const cv::Mat& bgr);

// yuyv: CV_8UC2 with an even width. Throws std::invalid_argument otherwise.
cv::Mat yuyv_to_bgr(const cv::Mat& yuyv);

}  // namespace naoloop::vision
