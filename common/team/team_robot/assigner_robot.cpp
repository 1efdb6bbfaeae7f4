#include "team/team_robot/assigner_robot.h"

#include <array>

namespace naoloop::team_robot {
namespace {

// The league lets robots talk in READY, SET and PLAYING only.
bool sending_state(team::GameState s) {
  return s == team::GameState::kReady || s == team::GameState::kSet || s == team::GameState::kPlaying;
}

}  // namespace

AssignerRobot::AssignerRobot(const TeamRobotConfig& c)
    : config_(c),
      assigner_(c.formation, c.method, c.player),
      gc_(c.team, c.team_size),
      budget_(c.team_size, c.budget_reserve),
      policy_(c.send) {}

void AssignerRobot::on_game_controller(const spl::GameControlData& data, double now_s) {
  gc_.update(data, now_s);
  if (gc_.known()) budget_.update(gc_.budget_remaining(), gc_.game_secs_left(now_s));
}

std::optional<spl::DropReason> AssignerRobot::on_datagram(const std::uint8_t* data, std::size_t size,
                                                          double now_s) {
  const auto parsed = spl::decode_team_message(data, size, config_.team, config_.team_size);
  if (!parsed.ok) return parsed.reason;
  if (!table_.receive(parsed.value, now_s)) return spl::DropReason::kStale;
  return std::nullopt;
}

team::Assignment AssignerRobot::decide(const team::TeammateState& perception, double now_s) {
  std::array<bool, 6> penalised{};
  for (int p = 1; p <= team::kMaxPlayers; ++p) penalised[static_cast<std::size_t>(p)] = !gc_.in_play(p);
  own_ = perception;
  own_.player = config_.player;
  own_.penalised = gc_.known() && penalised[static_cast<std::size_t>(config_.player)];
  own_.intention = last_.role_of_player[static_cast<std::size_t>(config_.player)];
  last_ = assigner_.decide(table_.team(now_s, penalised, gc_.known()), gc_.game(now_s), now_s);
  ++cycle_;
  return last_;
}

spl::TeamMessage AssignerRobot::own_message() const {
  spl::TeamMessage m;
  m.team = static_cast<std::uint8_t>(config_.team);
  m.player = static_cast<std::uint8_t>(config_.player);
  m.sequence = sequence_;
  m.fallen = own_.fallen;
  m.penalised = own_.penalised;
  m.ball_seen = own_.ball_seen;
  m.intention = static_cast<std::uint8_t>(last_.role_of_player[static_cast<std::size_t>(config_.player)]);
  m.x_m = own_.pose.x_m;
  m.y_m = own_.pose.y_m;
  m.theta_rad = own_.pose.theta_rad;
  m.pose_std_m = own_.pose_std_m;
  m.ball_x_m = own_.ball_x_m;
  m.ball_y_m = own_.ball_y_m;
  m.ball_age_s = own_.ball_age_s;
  m.assignment_hash = last_.hash();
  m.decision_cycle = static_cast<std::uint16_t>(cycle_);
  return m;
}

std::optional<std::vector<std::uint8_t>> AssignerRobot::poll_send(double now_s) {
  if (!sending_state(gc_.game(now_s).state) || own_.penalised) return std::nullopt;
  const spl::TeamMessage m = own_message();
  if (!policy_.should_send(m, now_s, budget_)) {
    if (!budget_.allows_send() && policy_.changed(m)) ++held_by_budget_;
    return std::nullopt;
  }
  policy_.on_sent(m, now_s);
  budget_.on_sent();
  ++sequence_;
  return spl::encode_team_message(m);
}

std::optional<TeammateBall> AssignerRobot::teammates_ball(double now_s) const {
  std::optional<TeammateBall> freshest;
  for (const team::TeammateState& s : table_.team(now_s, {}, false)) {
    if (s.player == config_.player || !s.ball_seen) continue;
    const double age_s = s.ball_age_s + s.heard_age_s;  // as told, plus since it was heard
    if (freshest && freshest->age_s <= age_s) continue;
    freshest = TeammateBall{s.player, s.ball_x_m, s.ball_y_m, age_s};
  }
  return freshest;
}

}  // namespace naoloop::team_robot
