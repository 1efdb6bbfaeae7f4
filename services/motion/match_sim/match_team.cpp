#include "motion/match_sim/match_team.h"

#include <chrono>
#include <cmath>

#include "motion/match_sim/world_image_publisher.h"
#include "team/core/formation.h"
#include "team/spl/message_budget.h"
#include "team/team_coordination/team_wire.h"
#include "team/team_sim/channel_model.h"

namespace naoloop::match_sim {
namespace {

using Clock = std::chrono::steady_clock;

team_sim::TeamRelayConfig relay_config(const MatchTeamConfig& c, int budget) {
  team_sim::TeamRelayConfig r;
  r.team = team_sim::kOurTeam;
  r.loss_rate = c.loss_rate;
  r.message_budget = budget;
  r.seed = team_sim::channel_seed(c.seed, static_cast<int>(std::lround(c.loss_rate * 100.0)));
  return r;
}

team::Pose2 pose_of(const Eigen::Isometry3d& torso) {
  const Eigen::Vector3d x_axis = torso.linear().col(0);
  return {torso.translation().x(), torso.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

// The match's robots are the team on the field: the GameController shows the others as substitutes.
team_sim::GameControllerFeedConfig feed_config(const MatchTeamConfig& config) {
  auto f = team_sim::feed_config_for(config.loss_rate, relay_config(config, 0).seed, config.seconds);
  f.our_players = config.robots;
  return f;
}

}  // namespace

MatchTeam::MatchTeam(dds::Participant& participant, const MatchTeamConfig& config)
    : config_(config),
      // The half is the first of a game (half_script): the GameController announces the whole game's
      // budget, and the robots pace it over this half and the 600 s still to come.
      budget_(spl::kMessageBudgetPerGame),
      gc_(team_sim::half_script(config.seconds)),
      feed_(feed_config(config)),
      relay_(relay_config(config, budget_)),
      gc_socket_(spl::Endpoint{"127.0.0.1", 0}),
      perception_writer_(participant, dds::topics::kTeamPerception),
      decision_reader_(participant, dds::topics::kTeamDecision),
      recorder_(kTeamCycleS, 1.0, 0.3, team::load_formation("").palang_duration_s),
      poses_(static_cast<std::size_t>(config.robots) + 1),
      fallen_(static_cast<std::size_t>(config.robots) + 1, false) {
  recorder_.set_formation(team::load_formation(""));
  timeline_.cycle_s = kTeamCycleS;
}

void MatchTeam::set_robot_ports(std::vector<spl::Endpoint> gc, std::vector<spl::Endpoint> team) {
  robot_gc_ = std::move(gc);
  relay_.set_robots(std::move(team));
}

bool MatchTeam::discovered() const {
  return perception_writer_.matched_readers() >= config_.robots &&
         decision_reader_.matched_writers() >= config_.robots;
}

void MatchTeam::note_pose(int robot, const msg::RobotPose& pose) {
  if (robot >= 1 && robot <= config_.robots) poses_[static_cast<std::size_t>(robot)] = pose;
}

void MatchTeam::note_fallen(int robot, bool fallen) {
  if (robot >= 1 && robot <= config_.robots) fallen_[static_cast<std::size_t>(robot)] = fallen;
}

void MatchTeam::on_cycle(const match_world::MatchWorld& world) {
  while (world.time_s() + 1e-9 >= static_cast<double>(cycle_) * kTeamCycleS) team_cycle(world);
}

void MatchTeam::team_cycle(const match_world::MatchWorld& world) {
  const double time_s = static_cast<double>(cycle_) * kTeamCycleS;
  gc_.advance(time_s, false, false);
  relay_.deliver(cycle_);
  const auto packets = feed_.step(gc_, time_s, cycle_, relay_.budget_remaining());
  for (int p = 1; p <= config_.robots; ++p) {
    const auto& packet = packets[static_cast<std::size_t>(p)];
    if (packet) gc_socket_.send_to(robot_gc_[static_cast<std::size_t>(p - 1)], *packet);
  }
  while (gc_socket_.receive(std::chrono::milliseconds(0))) {
    // The robots' return data: read and discarded.
  }
  publish_perceptions(time_s);
  const auto decided = collect_decisions();
  relay_.collect(cycle_);
  std::array<std::optional<team::Assignment>, 6> in_play{};
  for (int p = 1; p <= config_.robots; ++p) {
    if (decided[static_cast<std::size_t>(p)])
      last_[static_cast<std::size_t>(p)] = decided[static_cast<std::size_t>(p)];
    if (!gc_.penalised(p, false)) in_play[static_cast<std::size_t>(p)] = last_[static_cast<std::size_t>(p)];
  }
  recorder_.record(gc_.info(), in_play, judge_truth(world));
  team_sim::append_cycle(timeline_, gc_.info().state, in_play);
  ++cycle_;
}

void MatchTeam::publish_perceptions(double time_s) {
  for (int p = 1; p <= config_.robots; ++p) {
    team::TeammateState own;
    own.player = p;
    own.pose_std_m = 10.0;  // no estimate yet: lost
    own.fallen = fallen_[static_cast<std::size_t>(p)];
    if (const auto& pose = poses_[static_cast<std::size_t>(p)]) {
      if (const auto localized = team_coordination::localized_pose_from_wire(*pose)) {
        own.pose = localized->pose;
        own.pose_std_m = localized->pose_std_m;
      }
    }
    perception_writer_.write(
        team_coordination::perception_to_wire(own, robot_id(p), static_cast<std::uint32_t>(cycle_), time_s));
  }
}

std::array<std::optional<team::Assignment>, 6> MatchTeam::collect_decisions() {
  std::array<std::optional<team::Assignment>, 6> decided{};
  int answered = 0;
  const auto deadline = Clock::now() + std::chrono::duration<double>(config_.decision_timeout_s);
  while (answered < config_.robots && Clock::now() < deadline) {
    decision_reader_.wait_for_data(0.02);
    for (const auto& d : decision_reader_.take()) {
      const int p = d.player();
      if (d.cycle() != cycle_ || p < 1 || p > config_.robots || decided[static_cast<std::size_t>(p)])
        continue;
      decided[static_cast<std::size_t>(p)] = team_coordination::decision_from_wire(d);
      ++answered;
    }
  }
  missed_decisions_ += config_.robots - answered;
  return decided;
}

team_sim::WorldTruth MatchTeam::judge_truth(const match_world::MatchWorld& world) const {
  const match_world::WorldTruth t = world.truth();
  team_sim::WorldTruth out;
  for (int p = 1; p <= config_.robots; ++p) {
    team_sim::RobotTruth& r = out.ours[static_cast<std::size_t>(p)];
    r.pose = pose_of(t.robots[static_cast<std::size_t>(p - 1)].torso_in_world);
    r.fallen = t.robots[static_cast<std::size_t>(p - 1)].fallen;
    r.penalised = gc_.penalised(p, false);
  }
  out.ball_x_m = t.ball.position_m.x();
  out.ball_y_m = t.ball.position_m.y();
  out.goalkeeper = gc_.goalkeeper();
  return out;
}

team_sim::SyncMetrics MatchTeam::figures() const { return recorder_.finish(relay_.accepted(), budget_); }

}  // namespace naoloop::match_sim
