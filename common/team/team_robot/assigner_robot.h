// posts_roles and auction as a TeamRobot (team_robot.h): common/team/core's TaskAssigner on what the
// SPL team messages told (spl::TeammateTable), the league's send rules (READY, SET and PLAYING, never
// while penalised), spl::SendPolicy paced by this robot's share of spl::MessageBudget.
#pragma once

#include "team/claims/game_controller_view.h"
#include "team/core/task_assigner.h"
#include "team/spl/message_budget.h"
#include "team/spl/send_policy.h"
#include "team/spl/teammate_table.h"
#include "team/team_robot/team_robot.h"

namespace naoloop::team_robot {

class AssignerRobot final : public TeamRobot {
 public:
  explicit AssignerRobot(const TeamRobotConfig& config);

  void on_game_controller(const spl::GameControlData& data, double now_s) override;
  std::optional<spl::DropReason> on_datagram(const std::uint8_t* data, std::size_t size,
                                             double now_s) override;
  team::Assignment decide(const team::TeammateState& perception, double now_s) override;
  std::optional<std::vector<std::uint8_t>> poll_send(double now_s) override;
  int heard_within(double now_s, double age_s) const override { return table_.heard_within(now_s, age_s); }
  std::uint64_t sends_held_by_budget() const override { return held_by_budget_; }
  std::optional<TeammateBall> teammates_ball(double now_s) const override;

 private:
  spl::TeamMessage own_message() const;

  TeamRobotConfig config_;
  team::TaskAssigner assigner_;
  claims::GameControllerView gc_;
  spl::MessageBudget budget_;
  spl::SendPolicy policy_;
  spl::TeammateTable table_;
  team::TeammateState own_;
  team::Assignment last_;
  std::uint16_t sequence_ = 0;
  std::uint32_t cycle_ = 0;
  std::uint64_t held_by_budget_ = 0;
};

}  // namespace naoloop::team_robot
