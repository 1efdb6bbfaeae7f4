// The claims protocol as a TeamRobot (team_robot.h): claims::ClaimsRobot on its 42-byte message.
#pragma once

#include "team/claims/claims_robot.h"
#include "team/team_robot/team_robot.h"

namespace naoloop::team_robot {

class ClaimsTeamRobot final : public TeamRobot {
 public:
  explicit ClaimsTeamRobot(const TeamRobotConfig& config);

  void on_game_controller(const spl::GameControlData& data, double now_s) override {
    robot_.on_game_controller(data, now_s);
  }
  std::optional<spl::DropReason> on_datagram(const std::uint8_t* data, std::size_t size,
                                             double now_s) override;
  team::Assignment decide(const team::TeammateState& perception, double now_s) override {
    return robot_.decide(perception, now_s);
  }
  std::optional<std::vector<std::uint8_t>> poll_send(double now_s) override;
  int heard_within(double now_s, double age_s) const override { return robot_.heard_within(now_s, age_s); }
  std::uint64_t sends_held_by_budget() const override { return robot_.sends_held_by_budget(); }
  std::optional<TeammateBall> teammates_ball(double now_s) const override;

  const claims::ClaimsRobot& robot() const { return robot_; }

 private:
  int team_, team_size_;
  claims::ClaimsRobot robot_;
};

}  // namespace naoloop::team_robot
