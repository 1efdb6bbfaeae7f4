// A whole team in one process: every robot runs the robot's own code for its method
// (team_robot::TeamRobot, the code the team service runs: TaskAssigner with the SPL team message,
// spl::SendPolicy, spl::MessageBudget and spl::TeammateTable; or claims::ClaimsRobot) on bytes as on the
// wire, through one channel model (channel_model.h) for the team messages (LossyChannel) and for the
// GameController's packets (GameControllerFeed, the same loss rate), and walks in the TeamWorld. For unit
// tests and the in-process benchmark (the DDS run, a process per robot, is
// services/team/team_coordination's).
//
// Each cycle k: the GameController packets each robot received (2 Hz) -> the team messages due at k
// (sent in k - 1 - delay, its own included) -> each robot decides on its perception -> each robot
// sends if its policy says so -> metrics -> the decisions move the world (step). A robot the world
// has penalised (taken off the field) still decides, but its decision does not count.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "team/claims/claims_send_policy.h"
#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/spl/send_policy.h"
#include "team/team_robot/team_robot.h"
#include "team/team_sim/game_controller_feed.h"
#include "team/team_sim/lossy_channel.h"
#include "team/team_sim/sync_metrics.h"
#include "team/team_sim/team_world.h"

namespace naoloop::team_sim {

struct InProcessConfig {
  team::AssignmentMethod method = team::AssignmentMethod::kPostsRoles;
  team::Formation formation = team::default_formation();
  WorldConfig world;
  ChannelConfig channel;                  // message_budget < 0: budget_per_s * the script's duration
  double budget_per_s = 1200.0 / 1200.0;  // SPL: 1200 messages in two 10-minute halves
  bool gc_loss = true;                    // GameController packets lost at the channel's rate
  spl::SendPolicyConfig send{1.0, 6.0, 1.0, 1.0, 3.0};  // posts_roles, auction (the service's defaults)
  claims::ClaimsSendConfig claims_send;                 // claims
};

// The team on the field at one instant (for the formation pictures).
struct FieldSnapshot {
  double time_s = 0.0;
  team::GameInfo game;
  WorldTruth truth;
  std::array<team::Role, 6> claimed{};  // each robot's own role
  std::array<team::Pose2, 6> target{};  // and where its own decision sends it
  std::array<bool, 6> has_target{};
};

struct InProcessResult {
  SyncMetrics metrics;
  std::optional<FieldSnapshot> end_of_ready;   // the last READY cycle before the first SET
  std::optional<FieldSnapshot> early_playing;  // 3 s after the first PLAYING (Palang on its way)
};

// Sets the budget from budget_per_s when channel.message_budget < 0.
InProcessResult run_in_process(const InProcessConfig& config);

// The step-by-step form of the same run, for tools that look inside.
class InProcessTeam {
 public:
  explicit InProcessTeam(const InProcessConfig& config);
  void step();  // one cycle
  bool finished() const { return world_.finished(); }
  const TeamWorld& world() const { return world_; }
  const LossyChannel& channel() const { return channel_; }
  // The decisions of the last step() (empty for penalised robots).
  const std::array<std::optional<team::Assignment>, 6>& decisions() const { return decisions_; }
  const SyncMetricsRecorder& recorder() const { return recorder_; }
  SyncMetrics metrics() const {
    return recorder_.finish(channel_.sent(), channel_.budget(), channel_.bytes_sent(), channel_.refused());
  }
  const GameControllerFeed& game_controller_feed() const { return feed_; }
  // The world's state with each robot's claimed role, now.
  FieldSnapshot snapshot() const;

 private:
  static ChannelConfig channel_for(const InProcessConfig& config);
  static GameControllerFeedConfig feed_for(const InProcessConfig& config);

  InProcessConfig config_;
  TeamWorld world_;
  LossyChannel channel_;
  GameControllerFeed feed_;
  std::vector<std::unique_ptr<team_robot::TeamRobot>> robots_;  // [0] is player 1
  std::array<std::optional<team::Assignment>, 6> decisions_;
  TeamDecisions world_decisions_{};
  SyncMetricsRecorder recorder_;
};

}  // namespace naoloop::team_sim
