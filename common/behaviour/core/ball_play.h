// Playing the ball towards an aim point (the opponent goal centre; at our kick-off the Palang's post).
//
// The aim line through the ball: u = (aim - ball) / |aim - ball|, n = u turned +90 deg. The robot at
// P, in the ball's aim frame: s = (P - ball) . u (negative: behind the ball), l = (P - ball) . n.
//   walk through  s <= -behind_margin_m, |l| <= through_lateral_m and the heading within
//                 through_heading_rad of atan2(u): dribble (forward dribble_mps, sideways to centre the
//                 ball, turning to the aim), or, when the engine kicks, line a foot up with the ball and
//                 kick once it is within kick_reach_m in front and kick_lateral_tolerance_m of that foot.
//   wrong side    s > -behind_margin_m and |l| < 0.9 detour_m: to the detour point
//                 ball + detour_m sign(l) n - behind_ball_m u, beside and behind the ball on the
//                 robot's own side (l = 0: the left), facing the aim; from there the point behind
//                 the ball is a step sideways that never crosses the ball.
//   otherwise     to the point behind the ball B = ball - behind_ball_m u, facing the aim
//                 (walk_to_pose.h), so the path ends behind the ball looking at the aim.
#pragma once

#include "behaviour/core/behaviour_types.h"

namespace naoloop::behaviour {

// One cycle of the ball play; `ball` must be known. Actions: kGoAroundBall, kGoBehindBall, kDribble, kKick.
BehaviourOutput play_ball(const PoseEstimate& own, const TeamBall& ball, double aim_x_m, double aim_y_m,
                          const BehaviourParameters& parameters);

// The point behind the ball on the aim line, facing the aim.
team::Pose2 behind_ball_pose(const TeamBall& ball, double aim_x_m, double aim_y_m, double behind_m);

}  // namespace naoloop::behaviour
