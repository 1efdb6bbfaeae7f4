#include "motion/stability_experiments/run_metrics.h"

#include <algorithm>
#include <cmath>

namespace naoloop::stability_experiments {

RunMetrics metrics_of(const std::vector<double>& error_rad, double cycle_s, double band_rad, bool fell,
                      double window_s) {
  RunMetrics m;
  m.fell = fell;
  double sum_sq = 0;
  std::size_t last_out = 0;
  bool left_band = false;
  for (std::size_t k = 0; k < error_rad.size(); ++k) {
    const double e = std::abs(error_rad[k]);
    m.peak_torso_rad = std::max(m.peak_torso_rad, e);
    sum_sq += e * e;
    if (e > band_rad) {
      last_out = k;
      left_band = true;
    }
  }
  m.rms_torso_rad = error_rad.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(error_rad.size()));
  m.settle_s = fell ? window_s : (left_band ? static_cast<double>(last_out + 1) * cycle_s : 0.0);
  return m;
}

}  // namespace naoloop::stability_experiments
