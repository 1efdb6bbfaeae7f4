// A marker corner's residual (ReprojectionError or GroundPlaneError) with exact derivatives,
// evaluated on its sample's shared camera chain (optical_chain_cache.h) instead of its own.
//
// `Corner` provides `template <typename T> bool from_optical(const kinematics::Transform<T>&
// feet_optical, T* residual) const`: the corner's part of the model once T_F_optical is known.
// The result equals ceres::AutoDiffCostFunction<Corner, 2, kNumParams> on the same functor
// (the same Jets, seeded the same way); only the chain is shared.
#pragma once

#include <ceres/sized_cost_function.h>

#include <memory>

#include "calibration/core/optical_chain_cache.h"

namespace naoloop::calibration {

template <typename Corner>
class CachedCornerCost final : public ceres::SizedCostFunction<2, kNumParams> {
 public:
  CachedCornerCost(std::shared_ptr<const OpticalChainCache> chain, Corner corner)
      : chain_(std::move(chain)), corner_(std::move(corner)) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* p = parameters[0];
    if (jacobians == nullptr || jacobians[0] == nullptr) {
      return corner_.from_optical(chain_->value(p), residuals);
    }
    OpticalChainCache::Jet r[2];
    if (!corner_.from_optical(chain_->with_derivatives(p), r)) return false;
    for (int i = 0; i < 2; ++i) {
      residuals[i] = r[i].a;
      for (int j = 0; j < kNumParams; ++j) jacobians[0][i * kNumParams + j] = r[i].v[j];  // row-major
    }
    return true;
  }

 private:
  std::shared_ptr<const OpticalChainCache> chain_;
  Corner corner_;
};

}  // namespace naoloop::calibration
