// One robot of the claims protocol: what it hears (GameController packets, teammates' messages),
// what it decides each cycle and what it sends. The DDS service and the in-process simulation run
// this same class, so the simulation measures what plays.
//
// Each cycle (decide):
//   1. the GameController view gives the situation, the field players in play and the keeper
//      (game_controller_view.h); without a GameController packet the robot claims nothing;
//   2. the Leader claim (leader_claim.h): this robot takes it when its time to the Leader's place
//      (the ball in PLAYING, the kick-off spot before) beats the holder's by the bonus (2 s; 1 s
//      before PLAYING, MRL), or when no claim is valid and it is the fastest it knows of (or has
//      waited its rank's turn);
//   3. the posts' authority (the lowest-numbered robot in play) makes a new epoch when the situation,
//      the Leader2 rule or the players in play changed stale_replan_s ago (until then the stale epoch
//      resolves the same on every robot), or when a new plan shortens the longest walk by more than
//      replan_gain_m of walking (NaoDevils use 1 m; 2 m here, fewer epochs under loss), at most
//      every min_epoch_interval_s;
//   4. resolve_roles (posts_epoch.h) on the situation, the claim and the epoch.
// A claim this robot takes and an epoch it makes are proposals: they go out in its next message and
// take effect for this robot too only when it hears that message back (a robot hears its own
// broadcast), like for the teammates that heard it (the way the TaskAssigner methods decide on the
// looped-back message). A handover (a claim taken from a valid holder) and every epoch but the first
// wait until this robot has the send tokens for the message and its repeats, and are scheduled
// handover_delay_s / epoch_delay_s after arrival: the repeats and relays within that time reach most of the
// robots that missed the first message, so the old and the new Leader switch together (no two Leaders, no
// none) and the posts change together. Receiving: a newer claim or epoch is adopted (a proposal it supersedes
// is dropped); an older one in a teammate's message means that teammate missed it, and this robot relays
// (sends) after relay_delay_s * its player number unless another teammate's message carrying the same claim
// and epoch came first.
#pragma once

#include <array>
#include <optional>

#include "team/claims/claims_message.h"
#include "team/claims/claims_send_policy.h"
#include "team/claims/claims_table.h"
#include "team/claims/game_controller_view.h"
#include "team/claims/posts_epoch.h"
#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/spl/game_control_data.h"
#include "team/spl/message_budget.h"

namespace naoloop::claims {

struct ClaimsRobotConfig {
  int player = 1;
  int team = 1;
  int team_size = team::kMaxPlayers;
  team::Formation formation = team::default_formation();
  ClaimsSendConfig send;
  double min_epoch_interval_s = 15.0;
  double replan_gain_m = 2.0;
  double relay_delay_s = 0.15;
  double claim_wait_per_rank_s = 0.5;  // leader_claim.h: ClaimWait
  bool relay_news = true;  // pass a newly heard claim or epoch on once (the first relay cancels the rest)
  double relay_news_tokens = 3.0;  // only with this many send tokens left (claims_send_policy.h)
  double handover_delay_s = 1.5;
  double epoch_delay_s = 1.5;
  double stale_replan_s = 3.0;      // an epoch stale since this long is re-planned
  double proposal_timeout_s = 0.5;  // a claim not sent within this is dropped (decided again)
  int budget_reserve = 0;           // team messages kept back for the end of the game (spl::MessageBudget)
};

class ClaimsRobot {
 public:
  explicit ClaimsRobot(ClaimsRobotConfig config);

  void on_game_controller(const spl::GameControlData& data, double now_s);
  // Every message heard, this robot's own looped-back broadcast included. False if a teammate's
  // message was stale (a sequence not newer than the one held) and ignored.
  bool on_message(const ClaimsMessage& message, double now_s);
  // This cycle's decision from `perception` (own pose, ball, fallen; player and intention ignored).
  team::Assignment decide(const team::TeammateState& perception, double now_s);
  // The message to send now, if the send policy says so (counted as sent).
  std::optional<ClaimsMessage> poll_send(double now_s);

  // The claim in effect; one heard but scheduled; one taken but not yet heard back.
  const LeaderClaim& claim() const { return claim_; }
  const std::optional<LeaderClaim>& scheduled_claim() const { return scheduled_claim_; }
  const std::optional<LeaderClaim>& proposed_claim() const { return proposed_claim_; }
  const PostsEpoch& epoch() const { return epoch_; }
  const std::optional<PostsEpoch>& scheduled_epoch() const { return scheduled_epoch_; }
  const GameControllerView& game_controller() const { return gc_; }
  const ClaimsSendPolicy& send_policy() const { return policy_; }
  int player() const { return config_.player; }
  const ClaimsTable& table() const { return table_; }
  // Players heard within age_s of now_s (this robot's own broadcast included).
  int heard_within(double now_s, double age_s) const;
  // Sends an event asked for that this robot's share of the budget held back.
  std::uint64_t sends_held_by_budget() const { return held_by_budget_; }

 private:
  TeamFrame frame_for(double now_s) const;
  // Send tokens a handover or a new epoch waits for: the message and its repeats.
  double proposal_tokens() const;
  double own_time_to_leader_place_s(const TeamFrame& frame) const;
  void update_claim(const TeamFrame& frame, double own_time_s, double now_s);
  void update_epoch(const TeamFrame& frame, double now_s);
  bool leader2_rule(const TeamFrame& frame) const;
  std::array<team::TeammateState, 6> states(double now_s) const;
  void note_agreement(const ClaimsMessage& message, double now_s);
  void merge(const ClaimsMessage& message, double now_s);
  void merge_claim(const LeaderClaim& claim, double now_s);
  void merge_epoch(const PostsEpoch& epoch, double now_s);
  void activate_due(double now_s);
  const LeaderClaim& newest_claim() const { return scheduled_claim_ ? *scheduled_claim_ : claim_; }
  const PostsEpoch& newest_epoch() const { return scheduled_epoch_ ? *scheduled_epoch_ : epoch_; }
  ClaimsMessage build_message(double now_s) const;

  ClaimsRobotConfig config_;
  GameControllerView gc_;
  spl::MessageBudget budget_;
  ClaimsTable table_;
  ClaimsSendPolicy policy_;
  team::TeammateState own_;
  double own_time_s_ = kTimeToBallMax_s;
  LeaderClaim claim_;
  double claim_stamp_s_ = 0.0;                 // when claim_.time_to_ball_s was valid
  double claim_valid_s_ = 0.0;                 // the last cycle the claim was valid
  std::optional<LeaderClaim> proposed_claim_;  // sent or to be sent, not yet heard back
  double proposed_s_ = 0.0;
  std::optional<LeaderClaim> scheduled_claim_;
  double claim_due_s_ = 0.0;
  PostsEpoch epoch_;
  std::optional<PostsEpoch> proposed_epoch_;
  std::optional<PostsEpoch> scheduled_epoch_;
  double epoch_due_s_ = 0.0;
  double epoch_made_s_ = -1e9;
  double stale_since_s_ = 0.0;
  team::Assignment last_;
  bool urgent_ = false;
  bool relay_ = false;
  double relay_due_s_ = 0.0;
  std::uint16_t sequence_ = 0;
  double last_sent_time_s_ = kTimeToBallMax_s;
  bool last_sent_fallen_ = false;
  double own_heard_s_ = -1e9;  // when this robot last heard its own broadcast
  std::uint64_t held_by_budget_ = 0;
};

}  // namespace naoloop::claims
