#include "localization/field_features/colour_classes.h"

#include <algorithm>
#include <vector>

namespace naoloop::field_features {
namespace {

inline int luma_of(const cv::Vec3b& p) { return (77 * p[2] + 150 * p[1] + 29 * p[0]) >> 8; }
inline bool is_green(const cv::Vec3b& p, int margin) { return p[1] > std::max(p[0], p[2]) + margin; }

}  // namespace

ColourImage classify_colours(const cv::Mat& bgr, int first_row, const ColourSettings& s) {
  ColourImage out;
  out.classes = cv::Mat(bgr.rows, bgr.cols, CV_8U, cv::Scalar(kOther));
  out.luma = cv::Mat(bgr.rows, bgr.cols, CV_8U, cv::Scalar(0));
  first_row = std::clamp(first_row, 0, bgr.rows);
  std::vector<int> green_luma;
  for (int v = first_row; v < bgr.rows; v += s.sample_step_px) {
    const auto* row = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < bgr.cols; u += s.sample_step_px) {
      if (is_green(row[u], s.green_margin_dn)) green_luma.push_back(luma_of(row[u]));
    }
  }
  out.carpet_found = green_luma.size() >= 20;
  if (!green_luma.empty()) {
    std::nth_element(green_luma.begin(), green_luma.begin() + green_luma.size() / 2, green_luma.end());
    out.carpet_luma = green_luma[green_luma.size() / 2];
  } else {
    out.carpet_luma = 100;
  }
  const int contrast =
      std::max(s.white_min_contrast_dn, static_cast<int>(s.white_share * (250 - out.carpet_luma)));
  out.white_threshold = std::min(250, out.carpet_luma + contrast);
  out.line_threshold =
      std::min(250, out.carpet_luma + std::max(s.white_min_contrast_dn / 2,
                                               static_cast<int>(s.line_share * (250 - out.carpet_luma))));
  const int dark = static_cast<int>(s.dark_share * out.carpet_luma);
  for (int v = first_row; v < bgr.rows; ++v) {
    const auto* row = bgr.ptr<cv::Vec3b>(v);
    auto* cls = out.classes.ptr<std::uint8_t>(v);
    auto* y = out.luma.ptr<std::uint8_t>(v);
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b& p = row[u];
      const int l = luma_of(p);
      y[u] = static_cast<std::uint8_t>(l);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if (l >= out.white_threshold && hi - lo <= s.white_max_chroma_dn) {
        cls[u] = kWhite;
      } else if (is_green(p, s.green_margin_dn)) {
        cls[u] = kGreen;
      } else if (l < dark) {
        cls[u] = kDark;
      }
    }
  }
  return out;
}

}  // namespace naoloop::field_features
