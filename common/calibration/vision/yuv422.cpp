#include "calibration/vision/yuv422.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace naoloop::vision {

namespace {

inline unsigned char to_u8(double v) {
  return v <= 0.0 ? 0 : (v >= 255.0 ? 255 : static_cast<unsigned char>(v + 0.5));
}

}  // namespace

cv::Mat bgr_to_yuyv(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("bgr_to_yuyv: need a CV_8UC3 image");
  if (bgr.cols % 2 != 0) throw std::invalid_argument("bgr_to_yuyv: the image width must be even");
  cv::Mat out(bgr.rows, bgr.cols, CV_8UC2);
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* in = bgr.ptr<cv::Vec3b>(v);
    auto* o = out.ptr<unsigned char>(v);
    for (int u = 0; u < bgr.cols; u += 2) {
      double y[2], cb = 0.0, cr = 0.0;
      for (int k = 0; k < 2; ++k) {
        const double b = in[u + k][0], g = in[u + k][1], r = in[u + k][2];
        y[k] = 0.299 * r + 0.587 * g + 0.114 * b;
        cb += 0.5 * (-0.168736 * r - 0.331264 * g + 0.5 * b);
        cr += 0.5 * (0.5 * r - 0.418688 * g - 0.081312 * b);
      }
      o[2 * u + 0] = to_u8(y[0]);
      o[2 * u + 1] = to_u8(cb + 128.0);
      o[2 * u + 2] = to_u8(y[1]);
      o[2 * u + 3] = to_u8(cr + 128.0);
    }
  }
  return out;
}

cv::Mat yuyv_to_bgr(const cv::Mat& yuyv) {
  if (yuyv.empty() || yuyv.type() != CV_8UC2)
    throw std::invalid_argument("yuyv_to_bgr: need a CV_8UC2 image");
  if (yuyv.cols % 2 != 0) throw std::invalid_argument("yuyv_to_bgr: the image width must be even");
  const int pairs = yuyv.cols / 2;
  cv::Mat out(yuyv.rows, yuyv.cols, CV_8UC3);
  for (int v = 0; v < yuyv.rows; ++v) {
    const auto* in = yuyv.ptr<unsigned char>(v);
    auto* o = out.ptr<cv::Vec3b>(v);
    const auto cb_at = [&](int k) { return in[4 * std::clamp(k, 0, pairs - 1) + 1] - 128.0; };
    const auto cr_at = [&](int k) { return in[4 * std::clamp(k, 0, pairs - 1) + 3] - 128.0; };
    for (int u = 0; u < yuyv.cols; ++u) {
      const int k = u / 2;
      // Pixel 2k sits 0.5 left of pair k's centre, pixel 2k+1 0.5 right of it.
      const int other = (u % 2 == 0) ? k - 1 : k + 1;
      const double cb = 0.75 * cb_at(k) + 0.25 * cb_at(other);
      const double cr = 0.75 * cr_at(k) + 0.25 * cr_at(other);
      const double y = in[2 * u];
      o[u][2] = to_u8(y + 1.402 * cr);
      o[u][1] = to_u8(y - 0.344136 * cb - 0.714136 * cr);
      o[u][0] = to_u8(y + 1.772 * cb);
    }
  }
  return out;
}

}  // namespace naoloop::vision
