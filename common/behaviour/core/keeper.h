// The goalkeeper's place: on the line from the own goal centre G = (own_goal_x_m, 0) to the ball,
// distance_from_goal_m from G; where that point is farther than max_abs_y_m from the middle, the
// point of the same line at |y| = max_abs_y_m; never closer than 0.1 m to the goal line. It faces
// the ball. Without a ball (or a ball on or behind the goal line): G + (distance_from_goal_m, 0),
// facing +x.
#pragma once

#include "behaviour/core/behaviour_types.h"

namespace naoloop::behaviour {

team::Pose2 keeper_place(const TeamBall& ball, const team::FieldGeometry& field,
                         const KeeperParameters& keeper);

}  // namespace naoloop::behaviour
