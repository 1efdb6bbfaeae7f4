// The teammates' ball beside this robot's own sight of it: what breaks the field's point symmetry.
//
// The field looks the same from a pose and from its mirror image (field::FieldPose::mirrored), but the
// ball does not: a teammate that knows where it is says where the ball lies. A particle's pose places
// the robot's ball percept (robot frame, covariance S_own) in the field frame at f = (x, y) + R(theta) r;
// against the teammates' ball b (field frame, covariance S_team):
//   m^2 = (f - b)^T (R S_own R^T + S_team)^-1 (f - b),
// gated like every percept (measurement_model.h): a teammate's ball that is wrong, or a second ball,
// costs at most gate^2 in a frame. The mirror image puts the ball about 2 |b| away from where the team
// says, so a few frames decide the side.
#pragma once

#include <Eigen/Core>

#include "localization/field/field_pose.h"

namespace naoloop::amcl {

struct BallSighting {
  Eigen::Vector2d own_robot_m = Eigen::Vector2d::Zero();  // this frame's ball percept, robot frame
  Eigen::Matrix2d own_covariance_m2 = Eigen::Matrix2d::Identity();
  Eigen::Vector2d team_field_m = Eigen::Vector2d::Zero();  // the teammates' ball, field frame
  Eigen::Matrix2d team_covariance_m2 = Eigen::Matrix2d::Identity();
};

// Throws std::invalid_argument for a value that is not finite or a covariance that is not positive
// definite.
void check_ball_sighting(const BallSighting& ball);

// m^2 above for `pose`.
double ball_squared_mahalanobis(const field::FieldPose& pose, const BallSighting& ball);

}  // namespace naoloop::amcl
