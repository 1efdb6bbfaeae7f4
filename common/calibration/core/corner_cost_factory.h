// The cost functions of one sample's marker corners (2 rows each, ReprojectionError or
// GroundPlaneError). With exact derivatives the corners share the sample's camera chain
// (cached_corner_cost.h); numeric ones give each corner its own (the reference the exact ones are
// compared with). The caller owns what it returns; model and readings must outlive it.
#pragma once

#include <memory>

#include "calibration/core/cached_corner_cost.h"
#include "calibration/core/ground_plane_error.h"
#include "calibration/core/reprojection_error.h"

namespace naoloop::calibration {

class CornerCostFactory {
 public:
  CornerCostFactory(const MeasurementModel& model, const SampleKinematics& joints, DiffMode mode,
                    double numeric_relative_step)
      : model_(&model),
        joints_(joints),
        mode_(mode),
        step_(numeric_relative_step),
        chain_(mode == DiffMode::kAutomatic ? std::make_shared<OpticalChainCache>(model, joints) : nullptr) {}

  ceres::CostFunction* image(const camera::CameraIntrinsics& intrinsics,
                             const Eigen::Vector3d& corner_in_feet_m, const Eigen::Vector2d& detected_px,
                             double sigma_px) const {
    return make(ReprojectionError(*model_, joints_, intrinsics, corner_in_feet_m, detected_px, sigma_px));
  }

  ceres::CostFunction* ground(const Eigen::Vector2d& ray_normalized, const Eigen::Vector3d& corner_in_feet_m,
                              double sigma_m) const {
    return make(GroundPlaneError(*model_, joints_, ray_normalized, corner_in_feet_m, sigma_m));
  }

 private:
  template <typename Corner>
  ceres::CostFunction* make(const Corner& corner) const {
    if (chain_) return new CachedCornerCost<Corner>(chain_, corner);
    return make_cost_function<Corner, 2>(new Corner(corner), mode_, step_);
  }

  const MeasurementModel* model_;
  SampleKinematics joints_;
  DiffMode mode_;
  double step_;
  std::shared_ptr<const OpticalChainCache> chain_;
};

}  // namespace naoloop::calibration
