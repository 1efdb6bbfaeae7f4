#include "calibration/vision/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "calibration/vision/yuv422.h"
#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"

namespace naoloop::vision {
namespace {

// A number or [min, max] inside `bounds`.
void read_range(const config::Fields& f, const std::string& key, const config::Range& bounds, Range* r) {
  if (!f.has(key)) return;
  if (f.node()[key].IsScalar()) {
    r->min = r->max = f.number(key, bounds);
    return;
  }
  const std::vector<double> v = f.numbers(key, 2, 2, bounds);
  if (!(v[0] <= v[1])) throw f.error(key, "must be [min, max] with min <= max");
  r->min = v[0];
  r->max = v[1];
}

// Gamma encoding as a table over linear light [0, 1].
constexpr int kLut = 4096;
std::vector<float> gamma_table(double gamma) {
  std::vector<float> lut(kLut + 2);
  for (int k = 0; k <= kLut + 1; ++k) {
    lut[static_cast<std::size_t>(k)] =
        static_cast<float>(255.0 * std::pow(std::min(1.0, static_cast<double>(k) / kLut), 1.0 / gamma));
  }
  return lut;
}

// Illumination, white balance, gamma, noise and quantisation, per pixel: the 8-bit image.
cv::Mat expose(const cv::Mat& linear, const SensorSettings& s, const SensorDraw& d, std::uint64_t seed) {
  const int w = linear.cols, h = linear.rows;
  const std::vector<float> lut = gamma_table(s.gamma);
  cv::Mat noise(1, w, CV_32FC3);
  cv::RNG cvrng(seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL);
  const float gain[3] = {static_cast<float>(d.exposure * d.wb_b), static_cast<float>(d.exposure),
                         static_cast<float>(d.exposure * d.wb_r)};
  const double half_diag = 0.5 * std::hypot(w, h);
  const double gdx = std::cos(d.gradient_angle_rad) * d.gradient / half_diag;
  const double gdy = std::sin(d.gradient_angle_rad) * d.gradient / half_diag;
  const float read2 = static_cast<float>(d.read_noise_dn * d.read_noise_dn);
  const float shot = static_cast<float>(s.shot_noise_dn2_per_dn);
  const bool linear_lut = std::abs(s.gamma - 1.0) < 1e-12;
  cv::Mat bgr(h, w, CV_8UC3);
  for (int v = 0; v < h; ++v) {
    const auto* px = linear.ptr<cv::Vec3f>(v);
    cvrng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
    const auto* nz = noise.ptr<cv::Vec3f>(0);
    auto* o = bgr.ptr<cv::Vec3b>(v);
    const double dy = v - 0.5 * (h - 1);
    for (int u = 0; u < w; ++u) {
      const double dx = u - 0.5 * (w - 1);
      const double r2 = (dx * dx + dy * dy) / (half_diag * half_diag);
      const float field = static_cast<float>((1.0 + gdx * dx + gdy * dy) * (1.0 - d.vignetting * r2));
      for (int ch = 0; ch < 3; ++ch) {
        const float lin = std::clamp(px[u][ch] * gain[ch] * field, 0.0f, 1.0f);
        float dn;
        if (linear_lut) {
          dn = 255.0f * lin;
        } else {
          const float x = lin * kLut;
          const int k = static_cast<int>(x);
          const float t = x - static_cast<float>(k);
          dn = lut[static_cast<std::size_t>(k)] +
               t * (lut[static_cast<std::size_t>(k + 1)] - lut[static_cast<std::size_t>(k)]);
        }
        if (read2 > 0.0f || shot > 0.0f) dn += std::sqrt(read2 + shot * dn) * nz[u][ch];
        o[u][ch] = cv::saturate_cast<uchar>(dn);
      }
    }
  }
  return bgr;
}

}  // namespace

SensorSettings SensorSettings::ideal() {
  SensorSettings s;
  s.exposure = {1.0, 1.0};
  s.white_balance_jitter = 0.0;
  s.saturation = {1.0, 1.0};
  s.illumination_gradient = {0.0, 0.0};
  s.vignetting = {0.0, 0.0};
  s.blur_sigma_px = {0.0, 0.0};
  s.read_noise_dn = {0.0, 0.0};
  s.shot_noise_dn2_per_dn = 0.0;
  s.gamma = 1.0;
  s.yuv422 = false;
  return s;
}

void SensorSettings::validate() const {
  const auto check = [](const Range& r, double lo, double hi, const char* name) {
    if (!(r.min >= lo && r.max <= hi && r.min <= r.max)) {
      throw std::invalid_argument(std::string("render setting '") + name + "' out of range");
    }
  };
  check(exposure, 0.01, 100.0, "exposure");
  check(saturation, 0.0, 1.0, "saturation");
  check(illumination_gradient, 0.0, 0.9, "illumination_gradient");
  check(vignetting, 0.0, 0.95, "vignetting");
  check(blur_sigma_px, 0.0, 20.0, "blur_sigma_px");
  check(read_noise_dn, 0.0, 100.0, "read_noise_dn");
  if (!(white_balance_jitter >= 0.0 && white_balance_jitter < 0.9)) {
    throw std::invalid_argument("render setting 'white_balance_jitter' out of range");
  }
  if (!(shot_noise_dn2_per_dn >= 0.0))
    throw std::invalid_argument("render setting 'shot_noise_dn2_per_dn' < 0");
  if (!(gamma >= 0.2 && gamma <= 5.0)) throw std::invalid_argument("render setting 'gamma' out of range");
}

std::vector<std::string> sensor_setting_keys() {
  return {"exposure",      "white_balance_jitter",
          "saturation",    "illumination_gradient",
          "vignetting",    "blur_sigma_px",
          "read_noise_dn", "shot_noise_dn2_per_dn",
          "gamma",         "yuv422"};
}

void read_sensor_settings(const config::Fields& root, SensorSettings* s) {
  using config::Range;
  read_range(root, "exposure", Range::closed(0.01, 100.0), &s->exposure);
  read_range(root, "saturation", Range::closed(0.0, 1.0), &s->saturation);
  read_range(root, "illumination_gradient", Range::closed(0.0, 0.9), &s->illumination_gradient);
  read_range(root, "vignetting", Range::closed(0.0, 0.95), &s->vignetting);
  read_range(root, "blur_sigma_px", Range::closed(0.0, 20.0), &s->blur_sigma_px);
  read_range(root, "read_noise_dn", Range::closed(0.0, 100.0), &s->read_noise_dn);
  s->white_balance_jitter =
      root.number_or("white_balance_jitter", s->white_balance_jitter, {0.0, 0.9, false, true});
  s->shot_noise_dn2_per_dn =
      root.number_or("shot_noise_dn2_per_dn", s->shot_noise_dn2_per_dn, Range::closed(0.0, 100.0));
  s->gamma = root.number_or("gamma", s->gamma, Range::closed(0.2, 5.0));
  s->yuv422 = root.flag_or("yuv422", s->yuv422);
}

double draw(std::mt19937_64& rng, const Range& r) {
  if (r.max <= r.min) return r.min;
  return std::uniform_real_distribution<double>(r.min, r.max)(rng);
}

SensorDraw draw_sensor(std::mt19937_64& rng, const SensorSettings& s, int width_px) {
  SensorDraw d;
  d.exposure = draw(rng, s.exposure);
  d.wb_r = 1.0 + std::uniform_real_distribution<double>(-1.0, 1.0)(rng) * s.white_balance_jitter;
  d.wb_b = 1.0 + std::uniform_real_distribution<double>(-1.0, 1.0)(rng) * s.white_balance_jitter;
  d.saturation = draw(rng, s.saturation);
  d.gradient = draw(rng, s.illumination_gradient);
  d.gradient_angle_rad = std::uniform_real_distribution<double>(0.0, 2.0 * util::kPi)(rng);
  d.vignetting = draw(rng, s.vignetting);
  d.blur_sigma_px = draw(rng, s.blur_sigma_px) * width_px / 640.0;
  d.read_noise_dn = draw(rng, s.read_noise_dn);
  return d;
}

cv::Vec3f to_linear_bgr(const Rgb& c, double gamma) {
  const auto lin = [gamma](double v) {
    return static_cast<float>(std::pow(std::clamp(v / 255.0, 0.0, 1.0), gamma));
  };
  return {lin(c.b), lin(c.g), lin(c.r)};
}

cv::Vec3f desaturate(const cv::Vec3f& c, double s) {
  const float grey = (c[0] + c[1] + c[2]) / 3.0f;
  const float k = static_cast<float>(s);
  return {grey + k * (c[0] - grey), grey + k * (c[1] - grey), grey + k * (c[2] - grey)};
}

cv::Mat sensor_image(cv::Mat& linear, const SensorSettings& s, const SensorDraw& d, std::uint64_t seed) {
  if (s.yuv422 && linear.cols % 2 != 0)
    throw std::invalid_argument("render: YUV422 needs an even image width");
  if (d.blur_sigma_px > 0.02) {
    cv::GaussianBlur(linear, linear, cv::Size(0, 0), d.blur_sigma_px, d.blur_sigma_px, cv::BORDER_REFLECT);
  }
  cv::Mat bgr = expose(linear, s, d, seed);
  if (s.yuv422) bgr = yuyv_to_bgr(bgr_to_yuyv(bgr));
  return bgr;
}

}  // namespace naoloop::vision
