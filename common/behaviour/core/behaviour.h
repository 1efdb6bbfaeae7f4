// One robot's behaviour: from its pose estimate, its part of the team's decision, the team ball and
// the game state to one walk command per cycle. Not a strategy: the team (common/team) decides who
// goes where; this walks there and plays the ball.
//
// RULES (in this order; frames and units: behaviour_types.h)
//   1. stand: INITIAL, SET, FINISHED, penalised, no role (kNone), or a position standard deviation
//      above lost_position_std_m (lost: walking would follow a wrong pose).
//   2. after a kick request, stand for kick_hold_s (the engine kicks; one request, one kick).
//   3. READY: walk to the decision's target (the kick-off positions), walk_to_pose.h.
//   4. PLAYING:
//      GoalKeeper  to keeper_place() (keeper.h): between the ball and the goal centre.
//      Leader      with a ball seen within max_age_s: play_ball() (ball_play.h) towards the opponent
//                  goal centre; at our kick-off, within palang_window_s, towards the Palang's post
//                  (the report's kick-off pass: "the leader player passes the ball to the palang
//                  robot which goes to its position in opponent half, receives the pass and kicks
//                  toward the goal"); at their kick-off, within defend_window_s, to the point behind
//                  the ball just outside the centre circle. No ball: to the decision's target.
//      Palang      at our kick-off, within palang_window_s: to its post, and once the ball is within
//                  receive_radius_m of it, play_ball() towards the opponent goal; else its post.
//      the others  (Defender, Supporter, Leader2, Halfback, Forward) to the decision's target.
//   Walking to a target keeps an "at the target" flag (walk_to_pose.h's hysteresis) while the role
//   and the target stay (the target within leave_m of the one it arrived at).
// The kick is Walk2014's (common/motion/walk/kick_motion.h); with BallParameters::kick false (the
// preview engine, which stands on a kick request) the Leader dribbles: it walks through the ball.
#pragma once

#include "behaviour/core/behaviour_types.h"

namespace naoloop::behaviour {

class Behaviour {
 public:
  explicit Behaviour(BehaviourParameters parameters = {});
  // One cycle at now_s (seconds, any monotonic origin).
  BehaviourOutput step(const BehaviourInput& input, double now_s);
  const BehaviourParameters& parameters() const { return parameters_; }

 private:
  BehaviourOutput playing(const BehaviourInput& input);
  BehaviourOutput leader(const BehaviourInput& input);
  BehaviourOutput go_to(const PoseEstimate& own, const team::Pose2& target, team::Role role);
  bool ball_playable(const TeamBall& ball) const;

  BehaviourParameters parameters_;
  bool at_target_ = false;
  team::Role target_role_ = team::Role::kNone;
  team::Pose2 arrived_at_;
  double kick_until_s_ = -1e18;
};

}  // namespace naoloop::behaviour
