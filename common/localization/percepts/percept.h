// A feature found in an image, placed on the ground in the robot frame (README.md) with its
// covariance: what the localization's measurement model reads.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "localization/field/field_model.h"
#include "localization/percepts/covariance_model.h"

namespace naoloop::percepts {

struct Percept {
  field::FeatureType type = field::FeatureType::kLine;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();         // robot frame, on the ground
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity();  // of position_m
  double orientation_rad = 0.0;                                 // L, T, X only (field/README.md), robot frame
  double orientation_stddev_rad = 0.0;                          // 0 when the type has none
  // The parts of covariance_m2: the percept's own (pixel noise, floor) and what the frame's shared
  // angles add through shared_jacobian (covariance_model.h). Zero when the percept's source does not
  // say (covariance_m2 is then all there is).
  Eigen::Matrix2d independent_covariance_m2 = Eigen::Matrix2d::Zero();
  SharedJacobian shared_jacobian = SharedJacobian::Zero();  // d(position_m) / d(shared angles)
};

// One camera's image of the frame: the camera as the robot believes it placed, its id (which
// calibration applies), and the pixels of what was found.
struct PixelFeature {
  field::FeatureType type = field::FeatureType::kLine;
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
  // L, T, X: a second pixel along the feature's orientation (a point of its bisector or stem),
  // giving the orientation on the ground.
  Eigen::Vector2d direction_uv_px = Eigen::Vector2d::Zero();
};

// The percept of a pixel feature: back-projected through `camera`, its covariance from `model`.
// Empty when a ray does not meet the ground. `orientation_stddev_rad` is given to intersections.
std::optional<Percept> percept_from_pixel(const PixelFeature& feature, const GroundCamera& camera,
                                          kinematics::CameraId id, const GroundCovarianceModel& model,
                                          double orientation_stddev_rad);

}  // namespace naoloop::percepts
