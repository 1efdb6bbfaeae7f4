#include "behaviour/core/behaviour.h"

#include <array>
#include <cmath>

#include "behaviour/core/ball_play.h"
#include "behaviour/core/keeper.h"
#include "behaviour/core/walk_to_pose.h"

namespace naoloop::behaviour {
namespace {

using team::GameState;
using team::Role;

BehaviourOutput stand() { return BehaviourOutput{}; }

bool stands_in(GameState state) { return state != GameState::kReady && state != GameState::kPlaying; }

}  // namespace

const char* action_name(Action action) {
  static constexpr std::array<const char*, 9> kNames = {"stand",          "go_to_post", "align",
                                                        "at_post",        "keep_goal",  "go_around_ball",
                                                        "go_behind_ball", "dribble",    "kick"};
  const auto i = static_cast<std::size_t>(action);
  return i < kNames.size() ? kNames[i] : "stand";
}

Behaviour::Behaviour(BehaviourParameters parameters) : parameters_(parameters) {}

BehaviourOutput Behaviour::step(const BehaviourInput& in, double now_s) {
  if (stands_in(in.game.state) || in.game.penalised || in.order.role == Role::kNone ||
      !(in.own.position_std_m <= parameters_.lost_position_std_m)) {
    at_target_ = false;
    return stand();
  }
  if (now_s < kick_until_s_) {
    BehaviourOutput out;
    out.action = Action::kKick;
    return out;
  }
  BehaviourOutput out =
      in.game.state == GameState::kReady ? go_to(in.own, in.order.target, in.order.role) : playing(in);
  if (out.command.motion == Motion::kKick) kick_until_s_ = now_s + parameters_.ball.kick_hold_s;
  return out;
}

BehaviourOutput Behaviour::go_to(const PoseEstimate& own, const team::Pose2& target, Role role) {
  const double moved_m = std::hypot(target.x_m - arrived_at_.x_m, target.y_m - arrived_at_.y_m);
  const bool same = role == target_role_ && moved_m <= parameters_.go_to.leave_m;
  const GoToResult r = walk_to_pose(own, target, at_target_ && same, parameters_.go_to, parameters_.limits);
  if (r.at_target && !(at_target_ && same)) arrived_at_ = target;
  at_target_ = r.at_target;
  target_role_ = role;
  return r.output;
}

bool Behaviour::ball_playable(const TeamBall& ball) const {
  return ball.known && std::isfinite(ball.x_m) && std::isfinite(ball.y_m) &&
         ball.age_s <= parameters_.ball.max_age_s;
}

BehaviourOutput Behaviour::playing(const BehaviourInput& in) {
  const GameView& g = in.game;
  const KickoffParameters& k = parameters_.kickoff;
  switch (in.order.role) {
    case Role::kGoalKeeper: {
      TeamBall ball = in.ball;
      ball.known = ball_playable(in.ball);
      BehaviourOutput out =
          go_to(in.own, keeper_place(ball, parameters_.field, parameters_.keeper), Role::kGoalKeeper);
      if (out.action != Action::kAtPost) out.action = Action::kKeepGoal;
      return out;
    }
    case Role::kLeader:
      return leader(in);
    case Role::kPalang:
      if (g.our_kickoff && g.secs_since_playing < k.palang_window_s && ball_playable(in.ball) &&
          std::hypot(in.ball.x_m - in.own.pose.x_m, in.ball.y_m - in.own.pose.y_m) <= k.receive_radius_m) {
        at_target_ = false;
        return play_ball(in.own, in.ball, parameters_.field.opponent_goal_x_m(), 0.0, parameters_);
      }
      return go_to(in.own, in.order.target, Role::kPalang);
    default:
      return go_to(in.own, in.order.target, in.order.role);
  }
}

BehaviourOutput Behaviour::leader(const BehaviourInput& in) {
  const GameView& g = in.game;
  const KickoffParameters& k = parameters_.kickoff;
  if (!ball_playable(in.ball)) return go_to(in.own, in.order.target, Role::kLeader);
  double aim_x_m = parameters_.field.opponent_goal_x_m();
  double aim_y_m = 0.0;
  if (g.our_kickoff && g.secs_since_playing < k.palang_window_s && in.order.palang_assigned) {
    aim_x_m = in.order.palang_post.x_m;
    aim_y_m = in.order.palang_post.y_m;
  }
  if (!g.our_kickoff && g.secs_since_playing < k.defend_window_s) {
    const double outside_m = parameters_.field.centre_circle_diameter_m / 2 + 0.2;
    return go_to(in.own, behind_ball_pose(in.ball, aim_x_m, aim_y_m, outside_m), Role::kLeader);
  }
  at_target_ = false;
  return play_ball(in.own, in.ball, aim_x_m, aim_y_m, parameters_);
}

}  // namespace naoloop::behaviour
