// The pose estimate of a particle cloud: the weighted mean and covariance of its main cluster.
//
// The field is point symmetric, so a cloud may hold the mirror image of the true pose beside it (or
// random particles after an injection): the mean of the whole cloud would lie between them. The main
// cluster: the heaviest cell of cluster_radius_m x cluster_radius_m x cluster_radius_rad; its
// weighted mean; then twice, the weighted mean of every particle within the radii of the last mean.
// Covariance of (x_m, y_m, theta_rad) over those particles, headings as differences to the mean.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "localization/field/field_pose.h"

namespace naoloop::amcl {

struct Particle {
  field::FieldPose pose;
  double weight = 0.0;  // normalised: the cloud's weights sum to 1
};

struct PoseEstimate {
  field::FieldPose pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // m^2, m rad, rad^2
  double cluster_weight = 0.0;                               // the main cluster's share of the weight
};

PoseEstimate main_cluster_estimate(const std::vector<Particle>& particles, double radius_m,
                                   double radius_rad);

// The same with the estimate kept where it was: the cluster around `previous` (the weighted mean of
// the particles within the radii of it, re-centred twice) unless the main cluster weighs more than
// switch_ratio times it (or it holds no weight). An injection's particles, or the cloud's mirror
// image, take the estimate only once they hold clearly more of the weight than the track does; a
// single frame that favours them moves nothing.
PoseEstimate tracked_cluster_estimate(const std::vector<Particle>& particles, double radius_m,
                                      double radius_rad, const field::FieldPose& previous,
                                      double switch_ratio);

}  // namespace naoloop::amcl
