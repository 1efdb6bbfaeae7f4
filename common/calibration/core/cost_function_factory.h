// Wraps a residual functor in a Ceres cost function with automatic or central numeric derivatives.
// All functors take the one parameter block of kNumParams values (parameters.h).
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/numeric_diff_cost_function.h>

#include "calibration/core/parameters.h"
#include "calibration/core/settings.h"

namespace naoloop::calibration {

template <typename Functor, int kResiduals>
ceres::CostFunction* make_cost_function(Functor* functor, DiffMode mode, double numeric_relative_step) {
  if (mode == DiffMode::kAutomatic) {
    return new ceres::AutoDiffCostFunction<Functor, kResiduals, kNumParams>(functor);
  }
  ceres::NumericDiffOptions options;
  options.relative_step_size = numeric_relative_step;
  return new ceres::NumericDiffCostFunction<Functor, ceres::CENTRAL, kResiduals, kNumParams>(
      functor, ceres::TAKE_OWNERSHIP, kResiduals, options);
}

}  // namespace naoloop::calibration
