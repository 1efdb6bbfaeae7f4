#include "team/team_robot/claims_team_robot.h"

namespace naoloop::team_robot {
namespace {

claims::ClaimsRobotConfig robot_config(const TeamRobotConfig& c) {
  claims::ClaimsRobotConfig r;
  r.player = c.player;
  r.team = c.team;
  r.team_size = c.team_size;
  r.budget_reserve = c.budget_reserve;
  r.formation = c.formation;
  r.send = c.claims_send;
  r.send.team_size = c.team_size;
  return r;
}

}  // namespace

ClaimsTeamRobot::ClaimsTeamRobot(const TeamRobotConfig& c)
    : team_(c.team), team_size_(c.team_size), robot_(robot_config(c)) {}

std::optional<spl::DropReason> ClaimsTeamRobot::on_datagram(const std::uint8_t* data, std::size_t size,
                                                            double now_s) {
  const auto parsed = claims::decode_claims_message(data, size, team_, team_size_);
  if (!parsed.ok) return parsed.reason;
  if (!robot_.on_message(parsed.value, now_s)) return spl::DropReason::kStale;
  return std::nullopt;
}

std::optional<std::vector<std::uint8_t>> ClaimsTeamRobot::poll_send(double now_s) {
  const auto m = robot_.poll_send(now_s);
  if (!m) return std::nullopt;
  return claims::encode_claims_message(*m);
}

std::optional<TeammateBall> ClaimsTeamRobot::teammates_ball(double now_s) const {
  std::optional<TeammateBall> freshest;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (p == robot_.player()) continue;
    const team::TeammateState s = robot_.table().state(p, now_s, {});
    if (!s.ball_seen || (freshest && freshest->age_s <= s.ball_age_s)) continue;
    freshest = TeammateBall{p, s.ball_x_m, s.ball_y_m, s.ball_age_s};
  }
  return freshest;
}

}  // namespace naoloop::team_robot
