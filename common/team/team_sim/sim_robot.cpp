#include "team/team_sim/sim_robot.h"

#include <array>

#include "team/claims/claims_robot.h"
#include "team/claims/game_controller_view.h"
#include "team/core/task_assigner.h"
#include "team/spl/message_budget.h"
#include "team/spl/team_message.h"
#include "team/spl/teammate_table.h"

namespace naoloop::team_sim {
namespace {

bool sending_state(team::GameState s) {
  return s == team::GameState::kReady || s == team::GameState::kSet || s == team::GameState::kPlaying;
}

// posts_roles and auction: the cycle of services/team/team_coordination's TeamApp.
class AssignerRobot final : public SimRobot {
 public:
  explicit AssignerRobot(const SimRobotConfig& c)
      : config_(c),
        assigner_(c.formation, c.method, c.player),
        gc_(c.team),
        budget_(team::kMaxPlayers),
        policy_(c.send) {}

  void on_game_controller(const spl::GameControlData& data, double now_s) override {
    gc_.update(data, now_s);
    if (gc_.known()) budget_.update(gc_.budget_remaining(), gc_.game_secs_left(now_s));
  }
  void on_datagram(const std::vector<std::uint8_t>& bytes, double now_s) override {
    const auto parsed = spl::decode_team_message(bytes, config_.team, team::kMaxPlayers);
    if (parsed.ok) table_.receive(parsed.value, now_s);
  }
  team::Assignment decide(const team::TeammateState& perception, double now_s) override {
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
  std::optional<std::vector<std::uint8_t>> poll_send(double now_s) override {
    if (!sending_state(gc_.game(now_s).state) || own_.penalised) return std::nullopt;
    team::TeammateState s = own_;
    spl::TeamMessage m;
    m.team = static_cast<std::uint8_t>(config_.team);
    m.player = static_cast<std::uint8_t>(config_.player);
    m.sequence = sequence_;
    m.fallen = s.fallen;
    m.penalised = s.penalised;
    m.ball_seen = s.ball_seen;
    m.intention = static_cast<std::uint8_t>(last_.role_of_player[static_cast<std::size_t>(config_.player)]);
    m.x_m = s.pose.x_m;
    m.y_m = s.pose.y_m;
    m.theta_rad = s.pose.theta_rad;
    m.pose_std_m = s.pose_std_m;
    m.ball_x_m = s.ball_x_m;
    m.ball_y_m = s.ball_y_m;
    m.ball_age_s = s.ball_age_s;
    m.assignment_hash = last_.hash();
    m.decision_cycle = static_cast<std::uint16_t>(cycle_);
    if (!policy_.should_send(m, now_s, budget_)) return std::nullopt;
    policy_.on_sent(m, now_s);
    budget_.on_sent();
    ++sequence_;
    return spl::encode_team_message(m);
  }

 private:
  SimRobotConfig config_;
  team::TaskAssigner assigner_;
  claims::GameControllerView gc_;
  spl::MessageBudget budget_;
  spl::SendPolicy policy_;
  spl::TeammateTable table_;
  team::TeammateState own_;
  team::Assignment last_;
  std::uint16_t sequence_ = 0;
  std::uint32_t cycle_ = 0;
};

class ClaimsSimRobot final : public SimRobot {
 public:
  explicit ClaimsSimRobot(const SimRobotConfig& c) : team_(c.team), robot_(robot_config(c)) {}

  void on_game_controller(const spl::GameControlData& data, double now_s) override {
    robot_.on_game_controller(data, now_s);
  }
  void on_datagram(const std::vector<std::uint8_t>& bytes, double now_s) override {
    const auto parsed = claims::decode_claims_message(bytes, team_, team::kMaxPlayers);
    if (parsed.ok) robot_.on_message(parsed.value, now_s);
  }
  team::Assignment decide(const team::TeammateState& perception, double now_s) override {
    return robot_.decide(perception, now_s);
  }
  std::optional<std::vector<std::uint8_t>> poll_send(double now_s) override {
    const auto m = robot_.poll_send(now_s);
    if (!m) return std::nullopt;
    return claims::encode_claims_message(*m);
  }

 private:
  static claims::ClaimsRobotConfig robot_config(const SimRobotConfig& c) {
    claims::ClaimsRobotConfig r;
    r.player = c.player;
    r.team = c.team;
    r.formation = c.formation;
    r.send = c.claims_send;
    return r;
  }
  int team_;
  claims::ClaimsRobot robot_;
};

}  // namespace

std::unique_ptr<SimRobot> make_sim_robot(const SimRobotConfig& config) {
  if (config.method == team::AssignmentMethod::kClaims) return std::make_unique<ClaimsSimRobot>(config);
  return std::make_unique<AssignerRobot>(config);
}

}  // namespace naoloop::team_sim
