#include "localization/amcl/side_choice.h"

namespace naoloop::amcl {

double side_distance2_m2(const field::FieldPose& pose, const field::FieldPose& reference,
                         double heading_m_per_rad) {
  const double heading_m = heading_m_per_rad * field::wrap_angle_rad(pose.theta_rad - reference.theta_rad);
  return (pose.position_m() - reference.position_m()).squaredNorm() + heading_m * heading_m;
}

field::FieldPose nearer_of_pose_and_mirror(const field::FieldPose& pose, const field::FieldPose& reference,
                                           double heading_m_per_rad) {
  const field::FieldPose mirror = pose.mirrored();
  return side_distance2_m2(mirror, reference, heading_m_per_rad) <
                 side_distance2_m2(pose, reference, heading_m_per_rad)
             ? mirror
             : pose;
}

}  // namespace naoloop::amcl
