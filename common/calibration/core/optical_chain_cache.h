// The camera's place in the feet frame for one sample, T_F_optical(p) (measurement_model.h), kept
// for the last parameter values it was evaluated at, with and without derivatives.
//
// Every corner of a sample sees the marker through the same chain (support leg, head, camera
// correction); with exact derivatives that chain, in ceres::Jet<double, kNumParams>, is most of
// the solver's work. The corner cost functions of one sample share one cache, so the chain is
// computed once per evaluation point instead of once per corner. The cache is keyed on the exact
// parameter values, so what it returns is what the chain would compute; it is safe to share
// between Ceres' evaluation threads (a lock guards it).
#pragma once

#include <ceres/jet.h>

#include <array>
#include <mutex>

#include "calibration/core/measurement_model.h"

namespace naoloop::calibration {

class OpticalChainCache {
 public:
  using Jet = ceres::Jet<double, kNumParams>;

  // Holds a reference to `model` (it must outlive the cache) and a copy of the readings.
  OpticalChainCache(const MeasurementModel& model, const SampleKinematics& joints)
      : model_(&model), joints_(joints) {}

  // T_F_optical at p (kNumParams values).
  kinematics::Transform<double> value(const double* p) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!value_valid_ || !same(p, value_at_)) {
      value_ = model_->optical_in_feet(p, joints_);
      std::copy(p, p + kNumParams, value_at_.begin());
      value_valid_ = true;
    }
    return value_;
  }

  // T_F_optical at p with its derivatives by each of the kNumParams parameters.
  kinematics::Transform<Jet> with_derivatives(const double* p) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!jet_valid_ || !same(p, jet_at_)) {
      std::array<Jet, kNumParams> x;
      for (int i = 0; i < kNumParams; ++i) x[i] = Jet(p[i], i);
      jet_ = model_->optical_in_feet(x.data(), joints_);
      std::copy(p, p + kNumParams, jet_at_.begin());
      jet_valid_ = true;
    }
    return jet_;
  }

 private:
  static bool same(const double* p, const std::array<double, kNumParams>& at) {
    return std::equal(at.begin(), at.end(), p);
  }

  const MeasurementModel* model_;
  SampleKinematics joints_;
  mutable std::mutex mutex_;
  mutable bool value_valid_ = false;
  mutable bool jet_valid_ = false;
  mutable std::array<double, kNumParams> value_at_{};
  mutable std::array<double, kNumParams> jet_at_{};
  mutable kinematics::Transform<double> value_;
  mutable kinematics::Transform<Jet> jet_;
};

}  // namespace naoloop::calibration
