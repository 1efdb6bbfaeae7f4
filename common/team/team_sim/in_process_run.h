// A whole team in one process: every robot runs its own TaskAssigner on what its channel delivered,
// sends by its SendPolicy through the LossyChannel, and walks in the TeamWorld. For unit tests and
// the in-process benchmark (the DDS run, a process per robot, is services/team/team_coordination's).
//
// Each cycle k: the world's perception -> each robot builds its state (intention = its last decision)
// and sends it if its policy says so (cycle k); each robot takes the messages delivered at k (its own
// included) -> TaskAssigner::decide -> the decisions move the world (step).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/core/task_assigner.h"
#include "team/team_sim/lossy_channel.h"
#include "team/team_sim/send_policy.h"
#include "team/team_sim/sync_metrics.h"
#include "team/team_sim/team_world.h"
#include "team/team_sim/teammate_inbox.h"

namespace naoloop::team_sim {

struct InProcessConfig {
  team::AssignmentMethod method = team::AssignmentMethod::kPostsRoles;
  team::Formation formation = team::default_formation();
  WorldConfig world;
  ChannelConfig channel;                  // message_budget < 0: budget_per_s * the script's duration
  double budget_per_s = 1200.0 / 1200.0;  // SPL: 1200 messages in two 10-minute halves
  SendPolicyConfig send;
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
  SyncMetrics metrics() const { return recorder_.finish(channel_.sent(), channel_.budget()); }
  // The world's state with each robot's claimed role, now.
  FieldSnapshot snapshot() const;

 private:
  static ChannelConfig channel_for(const InProcessConfig& config);

  InProcessConfig config_;
  TeamWorld world_;
  LossyChannel channel_;
  std::vector<team::TaskAssigner> assigners_;  // [0] is player 1
  std::array<SendPolicy, 6> policies_;
  std::array<TeammateInbox, 6> inboxes_;
  std::array<std::optional<team::Assignment>, 6> decisions_;
  TeamDecisions world_decisions_{};
  SyncMetricsRecorder recorder_;
};

}  // namespace naoloop::team_sim
