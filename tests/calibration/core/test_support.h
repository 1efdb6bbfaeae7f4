// Shared fixtures for the calibration tests: the project's set-up and synthetic samples.
#pragma once

#include <cmath>
#include <string>

#include "calibration/core/calibrator.h"
#include "calibration/core/synthetic.h"

namespace naoloop::calibration::testing {

constexpr double kDeg = M_PI / 180.0;

inline const CalibrationSetup& default_setup() {
  static const CalibrationSetup setup = CalibrationSetup::load_default();
  return setup;
}

inline SampleSet synthetic(const ParamVector& hidden, double noise_px = 0.0, unsigned seed = 7) {
  SyntheticOptions options;
  options.hidden_offsets_rad = hidden;
  options.pixel_noise_px = noise_px;
  options.seed = seed;
  return make_synthetic_samples(default_setup(), CalibrationSettings::defaults().feet,
                                default_calibration_poses(), options);
}

inline double max_error_deg(const CalibrationResult& r, const ParamVector& truth) {
  double worst = 0.0;
  for (int i = 0; i < kNumParams; ++i) {
    if (r.enabled[i]) worst = std::max(worst, std::abs(r.estimate_rad[i] - truth[i]) / kDeg);
  }
  return worst;
}

inline std::string public_urdf_path() {
  return std::string(NAOLOOP_SOURCE_DIR) + "/../shared/reference/nao-public.urdf";
}

}  // namespace naoloop::calibration::testing
