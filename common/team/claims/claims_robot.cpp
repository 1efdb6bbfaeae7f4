#include "team/claims/claims_robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "team/claims/leader_claim.h"
#include "team/core/task_list.h"
#include "team/core/travel_cost.h"

namespace naoloop::claims {
namespace {

bool contains(const std::vector<int>& players, int p) {
  return std::find(players.begin(), players.end(), p) != players.end();
}

// The players an epoch gives a task (its Leader included).
std::vector<int> epoch_members(const PostsEpoch& e) {
  std::vector<int> out;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (e.post[static_cast<std::size_t>(p)] >= 0 || p == e.leader) out.push_back(p);
  }
  return out;
}

bool same_claim(const LeaderClaim& a, const LeaderClaim& b) {
  return a.holder == b.holder && a.sequence == b.sequence;
}

bool same_epoch(const PostsEpoch& a, const PostsEpoch& b) {
  return a.authority == b.authority && a.epoch == b.epoch;
}

}  // namespace

ClaimsRobot::ClaimsRobot(ClaimsRobotConfig config)
    : config_(std::move(config)),
      gc_(config_.team, config_.team_size),
      budget_(config_.team_size, config_.budget_reserve),
      policy_(config_.send) {
  if (config_.player < 1 || config_.player > team::kMaxPlayers)
    throw std::invalid_argument("ClaimsRobot: player must be 1..5, got " + std::to_string(config_.player));
}

void ClaimsRobot::on_game_controller(const spl::GameControlData& data, double now_s) {
  gc_.update(data, now_s);
  if (gc_.known()) budget_.update(gc_.budget_remaining(), gc_.game_secs_left(now_s));
}

void ClaimsRobot::note_agreement(const ClaimsMessage& m, double now_s) {
  const bool behind = supersedes(newest_claim(), m.leader) || epoch_newer(newest_epoch(), m.posts);
  if (behind && !relay_) {
    relay_ = true;
    relay_due_s_ = now_s + config_.relay_delay_s * config_.player;
  } else if (!behind && relay_ && same_claim(newest_claim(), m.leader) &&
             same_epoch(newest_epoch(), m.posts)) {
    relay_ = false;  // another teammate relayed it already
  }
}

void ClaimsRobot::merge_claim(const LeaderClaim& c, double now_s) {
  const double stamp_s = now_s - c.info_age_s;
  if (supersedes(c, newest_claim())) {
    if (c.activate_in_s > 0.0) {
      scheduled_claim_ = c;
      scheduled_claim_->activate_in_s = 0.0;
      claim_due_s_ = now_s + c.activate_in_s;
    } else {
      claim_ = c;
      claim_stamp_s_ = stamp_s;
      scheduled_claim_.reset();
    }
  } else if (same_claim(c, claim_) && stamp_s > claim_stamp_s_ && claim_.holder != config_.player) {
    claim_.time_to_ball_s = c.time_to_ball_s;
    claim_stamp_s_ = stamp_s;
  }
  if (proposed_claim_ && !supersedes(*proposed_claim_, newest_claim()))
    proposed_claim_.reset();  // heard or beaten
}

void ClaimsRobot::merge_epoch(const PostsEpoch& e, double now_s) {
  if (epoch_newer(e, newest_epoch())) {
    if (e.activate_in_s > 0.0) {
      scheduled_epoch_ = e;
      scheduled_epoch_->activate_in_s = 0.0;
      epoch_due_s_ = now_s + e.activate_in_s;
    } else {
      epoch_ = e;
      scheduled_epoch_.reset();
    }
  }
  if (proposed_epoch_ && !epoch_newer(*proposed_epoch_, newest_epoch())) proposed_epoch_.reset();
}

void ClaimsRobot::activate_due(double now_s) {
  if (scheduled_claim_ && now_s >= claim_due_s_ - 1e-9) {
    if (claim_.holder == config_.player && scheduled_claim_->holder != config_.player) {
      urgent_ = true;  // gave up the claim
      policy_.on_urgent(now_s);
    }
    claim_ = *scheduled_claim_;
    claim_stamp_s_ = now_s;
    scheduled_claim_.reset();
  }
  if (scheduled_epoch_ && now_s >= epoch_due_s_ - 1e-9) {
    epoch_ = *scheduled_epoch_;
    scheduled_epoch_.reset();
  }
}

void ClaimsRobot::merge(const ClaimsMessage& m, double now_s) {
  const LeaderClaim before_claim = newest_claim();
  const PostsEpoch before_epoch = newest_epoch();
  merge_claim(m.leader, now_s);
  merge_epoch(m.posts, now_s);
  // A claim or epoch newly heard is passed on once by robots with tokens to spare (the first relay
  // cancels the others'), so a robot that missed the original hears it again soon.
  const bool news = !same_claim(before_claim, newest_claim()) || !same_epoch(before_epoch, newest_epoch());
  if (news && m.player != config_.player && config_.relay_news && !relay_ &&
      policy_.tokens() >= config_.relay_news_tokens) {
    relay_ = true;
    relay_due_s_ = now_s + config_.relay_delay_s * config_.player;
  }
}

bool ClaimsRobot::on_message(const ClaimsMessage& m, double now_s) {
  if (m.player == config_.player) {  // own broadcast heard back: its proposals take effect
    own_heard_s_ = now_s;
    merge(m, now_s);
    return true;
  }
  if (!table_.receive(m, now_s)) return false;
  note_agreement(m, now_s);  // against what this robot knew before the message
  merge(m, now_s);
  return true;
}

int ClaimsRobot::heard_within(double now_s, double age_s) const {
  return (now_s - own_heard_s_ <= age_s ? 1 : 0) + table_.heard_within(now_s, age_s, config_.player);
}

double ClaimsRobot::proposal_tokens() const {
  return 1.0 + static_cast<double>(config_.send.repeat_after_s.size());
}

TeamFrame ClaimsRobot::frame_for(double now_s) const {
  const team::GameInfo game = gc_.game(now_s);
  TeamFrame f;
  f.situation = team::situation_of(game, config_.formation);
  f.ready = game.state != team::GameState::kPlaying;
  f.our_kickoff = game.our_kickoff;
  f.keeper = gc_.keeper();
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (gc_.in_play(p) && p != f.keeper) f.field_players.push_back(p);
  }
  if (f.ready) return f;  // the kick-off: the ball on the centre mark
  // The team ball: the freshest ball this robot knows (its own or a teammate's last told one).
  double best_age_s = own_.ball_seen ? own_.ball_age_s : 1e18;
  if (own_.ball_seen) {
    f.ball_x_m = own_.ball_x_m;
    f.ball_y_m = own_.ball_y_m;
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (p == config_.player || !gc_.in_play(p)) continue;
    const team::TeammateState s = table_.state(p, now_s, {});
    if (s.ball_seen && s.ball_age_s < best_age_s) {
      best_age_s = s.ball_age_s;
      f.ball_x_m = s.ball_x_m;
      f.ball_y_m = s.ball_y_m;
    }
  }
  return f;
}

double ClaimsRobot::own_time_to_leader_place_s(const TeamFrame& frame) const {
  if (!frame.ready)
    return team::travel_time_s(own_, frame.ball_x_m, frame.ball_y_m, config_.formation.travel);
  const auto& tasks = config_.formation.tasks(frame.situation);
  if (tasks.empty()) return kTimeToBallMax_s;
  const team::Pose2 spot =
      team::task_target(tasks.front(), config_.formation, 0.0, 0.0, true, frame.our_kickoff);
  return team::travel_time_s(own_, spot.x_m, spot.y_m, config_.formation.travel);
}

void ClaimsRobot::update_claim(const TeamFrame& frame, double own_time_s, double now_s) {
  const int self = config_.player;
  if (!contains(frame.field_players, self)) {
    proposed_claim_.reset();
    return;
  }
  if (claim_.holder == self) {
    claim_.time_to_ball_s = std::min(own_time_s, kTimeToBallMax_s);
    claim_stamp_s_ = now_s;
    return;
  }
  if (proposed_claim_ && now_s - proposed_s_ > config_.proposal_timeout_s) proposed_claim_.reset();  // unsent
  if (proposed_claim_ || scheduled_claim_) return;  // a claim on its way
  const bool valid = contains(frame.field_players, claim_.holder);
  if (valid) claim_valid_s_ = now_s;
  std::vector<RivalTime> rivals;
  for (int p : frame.field_players) {
    if (p == self) continue;
    const auto& m = table_.held(p);
    rivals.push_back({p, m ? m->own_time_to_ball_s : kTimeToBallMax_s});
  }
  LeaderClaim current = claim_;
  current.info_age_s = now_s - claim_stamp_s_;
  const double bonus_s = frame.ready ? config_.formation.hysteresis.leader_bonus_ready_s
                                     : config_.formation.hysteresis.leader_bonus_s;
  // A handover waits until this robot can send it with its repeats.
  if (valid && policy_.tokens() < proposal_tokens()) return;
  const ClaimWait wait{now_s - claim_valid_s_, config_.claim_wait_per_rank_s};
  if (decide_claim(current, valid, self, own_time_s, bonus_s, rivals, wait).take) {
    proposed_claim_ = next_claim(newest_claim(), self, own_time_s);
    proposed_claim_->activate_in_s = valid ? config_.handover_delay_s : 0.0;
    proposed_s_ = now_s;
    urgent_ = true;
    policy_.on_urgent(now_s);
  }
}

std::array<team::TeammateState, 6> ClaimsRobot::states(double now_s) const {
  std::array<team::TeammateState, 6> out{};
  const auto& tasks = config_.formation.tasks(team::Situation::kPlaying);
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    // A player never heard stands on a post of the formation (B-Human's dummy data).
    const std::size_t post = std::min<std::size_t>(static_cast<std::size_t>(p - 1), tasks.size() - 1);
    const team::Pose2 stand_in{tasks.empty() ? 0.0 : tasks[post].x_m, tasks.empty() ? 0.0 : tasks[post].y_m,
                               0.0};
    out[static_cast<std::size_t>(p)] = p == config_.player ? own_ : table_.state(p, now_s, stand_in);
  }
  return out;
}

bool ClaimsRobot::leader2_rule(const TeamFrame& frame) const {
  if (frame.ready || frame.leader == 0 || frame.field_players.size() < 3) return false;
  const team::Leader2Rule& rule = config_.formation.leader2;
  const double lx = frame.leader == config_.player
                        ? own_.pose.x_m
                        : (table_.held(frame.leader) ? table_.held(frame.leader)->x_m : frame.ball_x_m);
  const bool active = epoch_.leader2 && epoch_.situation == static_cast<int>(frame.situation);
  if (active)
    return frame.ball_x_m < rule.ball_x_below_m + rule.hysteresis_m &&
           lx > frame.ball_x_m - rule.leader_beyond_ball_m;
  return frame.ball_x_m < rule.ball_x_below_m - rule.hysteresis_m &&
         lx > frame.ball_x_m + rule.leader_beyond_ball_m;
}

void ClaimsRobot::update_epoch(const TeamFrame& frame, double now_s) {
  if (gc_.lowest_in_play() != config_.player || proposed_epoch_ || scheduled_epoch_) return;
  const bool leader2 = leader2_rule(frame);
  std::vector<int> members = frame.field_players;
  // A stale epoch (another situation, Leader2 rule or team) still resolves to a valid assignment,
  // the same on every robot that knows the same; it is re-planned once the GameController's change
  // has reached the team (stale_replan_s), so the robots do not switch twice.
  const bool stale = epoch_.situation != static_cast<int>(frame.situation) || epoch_.leader2 != leader2 ||
                     epoch_members(epoch_) != members;
  if (!stale) stale_since_s_ = now_s;
  const bool forced = epoch_.authority == 0 || (stale && now_s - stale_since_s_ >= config_.stale_replan_s);
  if (!forced && now_s - epoch_made_s_ < config_.min_epoch_interval_s) return;
  // A new epoch waits until the authority can send it with its repeats (the first one does not).
  if (epoch_.authority != 0 && policy_.tokens() < proposal_tokens()) return;
  const auto known = states(now_s);
  PostsEpoch plan = plan_posts(config_.formation, frame, leader2, known, epoch_);
  if (!forced) {
    const double gain_s = longest_walk_s(config_.formation, frame, epoch_, known) -
                          longest_walk_s(config_.formation, frame, plan, known);
    if (gain_s * config_.formation.travel.max_speed_mps <= config_.replan_gain_m) return;
    if (resolve_roles(config_.formation, frame, plan)
            .same_tasks(resolve_roles(config_.formation, frame, epoch_)))
      return;
  }
  plan.epoch = static_cast<std::uint16_t>(epoch_.epoch + 1);
  plan.authority = config_.player;
  plan.activate_in_s = epoch_.authority == 0 ? 0.0 : config_.epoch_delay_s;
  proposed_epoch_ = plan;
  epoch_made_s_ = now_s;
  urgent_ = true;
  policy_.on_urgent(now_s);
}

team::Assignment ClaimsRobot::decide(const team::TeammateState& perception, double now_s) {
  own_ = perception;
  own_.player = config_.player;
  own_.heard_age_s = 0.0;
  if (!gc_.known()) return last_ = team::Assignment{};
  activate_due(now_s);
  TeamFrame frame = frame_for(now_s);
  own_time_s_ = own_time_to_leader_place_s(frame);
  update_claim(frame, own_time_s_, now_s);
  frame.leader = contains(frame.field_players, claim_.holder) ? claim_.holder : 0;
  update_epoch(frame, now_s);
  last_ = resolve_roles(config_.formation, frame, epoch_);
  return last_;
}

ClaimsMessage ClaimsRobot::build_message(double now_s) const {
  ClaimsMessage m;
  m.team = static_cast<std::uint8_t>(config_.team);
  m.player = static_cast<std::uint8_t>(config_.player);
  m.sequence = sequence_;
  m.fallen = own_.fallen;
  m.ball_seen = own_.ball_seen;
  m.x_m = own_.pose.x_m;
  m.y_m = own_.pose.y_m;
  m.theta_rad = own_.pose.theta_rad;
  m.pose_std_m = own_.pose_std_m;
  m.ball_x_m = own_.ball_x_m;
  m.ball_y_m = own_.ball_y_m;
  m.ball_age_s = own_.ball_age_s;
  m.own_role = static_cast<std::uint8_t>(last_.role_of_player[static_cast<std::size_t>(config_.player)]);
  m.own_time_to_ball_s = own_time_s_;
  if (proposed_claim_) {
    m.leader = *proposed_claim_;
    m.leader.time_to_ball_s = std::min(own_time_s_, kTimeToBallMax_s);
  } else if (scheduled_claim_) {
    m.leader = *scheduled_claim_;
    m.leader.activate_in_s = std::max(0.1, claim_due_s_ - now_s);
  } else {
    m.leader = claim_;
    m.leader.info_age_s = std::max(0.0, now_s - claim_stamp_s_);
  }
  if (proposed_epoch_) {
    m.posts = *proposed_epoch_;
  } else if (scheduled_epoch_) {
    m.posts = *scheduled_epoch_;
    m.posts.activate_in_s = std::max(0.1, epoch_due_s_ - now_s);
  } else {
    m.posts = epoch_;
  }
  m.keeper = gc_.keeper();
  return m;
}

std::optional<ClaimsMessage> ClaimsRobot::poll_send(double now_s) {
  if (!gc_.known() || !gc_.in_play(config_.player)) return std::nullopt;
  const team::GameState state = gc_.game(now_s).state;
  if (state != team::GameState::kReady && state != team::GameState::kSet &&
      state != team::GameState::kPlaying)
    return std::nullopt;
  SendEvents e;
  e.holder = claim_.holder == config_.player;
  e.authority = gc_.lowest_in_play() == config_.player;
  e.urgent = urgent_;
  e.relay = relay_ && now_s >= relay_due_s_ - 1e-9;
  e.changed = own_.fallen != last_sent_fallen_ ||
              (e.holder && std::abs(own_time_s_ - last_sent_time_s_) > config_.send.time_change_s);
  if (!policy_.should_send(e, now_s, budget_, gc_.game_secs_left(now_s))) {
    if ((e.urgent || e.relay || e.changed) && !budget_.allows_send()) ++held_by_budget_;
    return std::nullopt;
  }
  ClaimsMessage m = build_message(now_s);
  ++sequence_;
  policy_.on_sent(now_s);
  budget_.on_sent();
  urgent_ = false;
  if (e.relay) relay_ = false;
  last_sent_time_s_ = own_time_s_;
  last_sent_fallen_ = own_.fallen;
  return m;
}

}  // namespace naoloop::claims
