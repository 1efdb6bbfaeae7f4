// Which of a pose and its mirror image (field::FieldPose::mirrored) a new particle takes when the
// frame cannot tell them apart: the one nearer a reference pose (the filter's last estimate).
//
// Near means both nearer in position and nearer in heading:
//   d^2 = |p - p_ref|^2 + (heading_m_per_rad * wrap(theta - theta_ref))^2.
// The mirror image of a pose at distance r from the centre mark lies 2 r away from it, turned by pi.
// Far from the centre mark the position decides; near it the positions of both lie within a metre
// and only the heading tells the pose the robot has from the one it would have on the other half
// facing the other way. A comparison by position alone there picks either about as often, and the
// injected particles turned by pi can then take the estimate over.
#pragma once

#include "localization/field/field_pose.h"

namespace naoloop::amcl {

// d^2 above, in m^2.
double side_distance2_m2(const field::FieldPose& pose, const field::FieldPose& reference,
                         double heading_m_per_rad);

// `pose` or `pose.mirrored()`, whichever has the smaller side_distance2_m2 to `reference`.
field::FieldPose nearer_of_pose_and_mirror(const field::FieldPose& pose, const field::FieldPose& reference,
                                           double heading_m_per_rad);

}  // namespace naoloop::amcl
