// The camera's sensor between a scene in linear light and the 8-bit image it delivers, shared by
// every renderer of synthetic camera images (the marker board's, renderer.h, and the field's,
// common/localization/field_render).
//
// The steps, in this order: lens blur (a Gaussian in linear light, sigma scaled with the width from
// 640 px), a gain per channel (exposure times a white balance jitter of red and blue), an
// illumination gradient across the image and vignetting towards its corners, gamma encoding, read
// and shot noise (sigma^2 = read^2 + shot * DN), quantisation to 8 bits and, as the NAO's cameras
// deliver them, YUV422 (chroma shared by pixel pairs, yuv422.h). Blur acts before everything else and
// every later step per pixel, so edges stay where the scene has them.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "calibration/camera/checkerboard.h"

namespace naoloop::config {
class Fields;
}

namespace naoloop::vision {

using camera::Rgb;

// A closed interval a per-frame value is drawn from uniformly.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

// How the sensor forms a frame. Ranges are drawn once per frame from the seed; set min == max to fix
// a value.
struct SensorSettings {
  Range exposure{0.8, 1.2};                // linear-light gain
  double white_balance_jitter = 0.08;      // red and blue gains drawn from [1 - j, 1 + j]
  Range saturation{0.75, 1.0};             // scene colours pulled towards grey (1: as configured)
  Range illumination_gradient{0.0, 0.15};  // brightness change from image centre to corner (fraction)
  Range vignetting{0.0, 0.3};              // brightness lost at the image corners (fraction)
  Range blur_sigma_px{0.35, 0.8};          // Gaussian lens blur at 640 px width (scales with width)
  Range read_noise_dn{1.0, 2.5};           // Gaussian noise sigma, 8-bit DN
  double shot_noise_dn2_per_dn = 0.015;    // signal-dependent noise variance, DN^2 per DN
  double gamma = 2.2;                      // encoding gamma (config colours are gamma encoded); 1: linear
  bool yuv422 = true;                      // pass the image through YUYV (chroma shared by pixel pairs)

  // No variation, no blur, no noise, linear output, no YUV422.
  static SensorSettings ideal();
  void validate() const;  // throws std::invalid_argument naming the setting
};

// The sensor's keys of a render file (config/vision/render.yaml): exposure, white_balance_jitter,
// saturation, illumination_gradient, vignetting, blur_sigma_px, read_noise_dn (each a number or
// [min, max]), shot_noise_dn2_per_dn, gamma, yuv422; absent keys keep their values in `s`.
void read_sensor_settings(const config::Fields& fields, SensorSettings* s);
std::vector<std::string> sensor_setting_keys();

// The values one frame draws (in this order from the frame's stream).
struct SensorDraw {
  double exposure = 1.0;
  double wb_r = 1.0;
  double wb_b = 1.0;
  double saturation = 1.0;
  double gradient = 0.0;
  double gradient_angle_rad = 0.0;
  double vignetting = 0.0;
  double blur_sigma_px = 0.0;  // at the image's width
  double read_noise_dn = 0.0;
};

SensorDraw draw_sensor(std::mt19937_64& rng, const SensorSettings& s, int width_px);
// A uniform draw from r (r.min when the range is empty).
double draw(std::mt19937_64& rng, const Range& r);

// A gamma-encoded 8-bit colour in linear light, BGR order.
cv::Vec3f to_linear_bgr(const Rgb& c, double gamma);
// `c` pulled towards its grey by 1 - s.
cv::Vec3f desaturate(const cv::Vec3f& c, double s);

// The 8-bit BGR image (CV_8UC3) of a linear-light scene (CV_32FC3, BGR): blur, gain, illumination,
// gamma, noise (from `seed`), quantisation, then YUV422 when the settings ask (even width needed:
// std::invalid_argument otherwise). `linear` is blurred in place.
cv::Mat sensor_image(cv::Mat& linear, const SensorSettings& s, const SensorDraw& d, std::uint64_t seed);

}  // namespace naoloop::vision
