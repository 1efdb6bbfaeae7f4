#include "motion/match_sim/match_judge.h"

#include <cmath>
#include <limits>

#include "motion/match_world/match_world_config.h"

namespace naoloop::match_sim {
namespace {

constexpr double kSampleEveryS = 0.1;
constexpr double kGoalHalfWidthM = 0.75;  // SPL goal: 1.5 m between the posts' inner faces

PathPoint point_of(double time_s, const Eigen::Isometry3d& torso) {
  const Eigen::Vector3d x_axis = torso.linear().col(0);
  return {time_s, torso.translation().x(), torso.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

double rms(double sum_sq, int count) {
  return count > 0 ? std::sqrt(sum_sq / count) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

MatchJudge::MatchJudge(int robots)
    : fallen_(static_cast<std::size_t>(robots), false),
      playing_errors_(static_cast<std::size_t>(robots)),
      all_errors_(static_cast<std::size_t>(robots)),
      upright_errors_(static_cast<std::size_t>(robots)),
      ball_errors_(static_cast<std::size_t>(robots)),
      penalised_since_s_(static_cast<std::size_t>(robots)),
      penalised_(static_cast<std::size_t>(robots), false) {
  v_.robots.resize(static_cast<std::size_t>(robots));
}

void MatchJudge::on_cycle(const match_world::WorldTruth& truth, bool playing,
                          const std::vector<bool>& penalised) {
  if (playing != playing_) playing_since_s_.push_back(truth.time_s);
  playing_ = playing;
  for (std::size_t k = 0; k < penalised_.size() && k < penalised.size(); ++k) {
    if (penalised[k] != penalised_[k]) penalised_since_s_[k].push_back(truth.time_s);
    penalised_[k] = penalised[k];
  }
  const bool sample = truth.time_s + 1e-9 >= next_sample_s_;
  if (sample) next_sample_s_ += kSampleEveryS;
  for (std::size_t k = 0; k < v_.robots.size(); ++k) {
    RobotVerdict& r = v_.robots[k];
    const physics::GroundTruth& g = truth.robots[k];
    if (g.fallen && !fallen_[k]) {
      ++r.falls;
      r.fall_times_s.push_back(truth.time_s);
    }
    fallen_[k] = g.fallen;
    if (!sample) continue;
    const PathPoint p = point_of(truth.time_s, g.torso_in_world);
    if (!r.truth.empty()) r.distance_m += std::hypot(p.x_m - r.truth.back().x_m, p.y_m - r.truth.back().y_m);
    r.truth.push_back(p);
  }
  const bool touched = truth.ball_contacts_with_players > 0;
  if (touched && !ball_touched_) ++v_.ball_touches;
  ball_touched_ = touched;
  const Eigen::Vector3d& b = truth.ball.position_m;
  const bool in_goal = std::abs(b.x()) > match_world::kFieldLengthM / 2 && std::abs(b.y()) < kGoalHalfWidthM;
  if (in_goal && !ball_in_goal_) ++(b.x() > 0 ? v_.goals_for : v_.goals_against);
  ball_in_goal_ = in_goal;
}

namespace {

// Whether a flag that started false and toggled at `changes_s` was set at time_s.
bool set_at(const std::vector<double>& changes_s, double time_s) {
  bool set = false;
  for (const double change_s : changes_s) {
    if (change_s > time_s) break;
    set = !set;
  }
  return set;
}

}  // namespace

bool MatchJudge::in_play_at(std::size_t robot, double time_s) const {
  return set_at(playing_since_s_, time_s) && !set_at(penalised_since_s_[robot], time_s);
}

void MatchJudge::on_pose(int robot, const msg::RobotPose& pose,
                         const std::map<std::uint64_t, ImageInstant>& instants) {
  if (robot < 1 || robot > static_cast<int>(v_.robots.size())) return;
  const std::size_t k = static_cast<std::size_t>(robot - 1);
  RobotVerdict& r = v_.robots[k];
  ++r.poses;
  const auto it = instants.find(pose.stamp_ns());
  if (it == instants.end()) return;
  ++r.poses_paired;
  const double time_s = it->second.time_s;
  const PathPoint truth = point_of(time_s, it->second.truth.robots[k].torso_in_world);
  r.estimate.push_back({time_s, pose.pose().x_m(), pose.pose().y_m(), pose.pose().theta_rad()});
  r.truth_at_estimate.push_back(truth);
  const double e2 = std::pow(pose.pose().x_m() - truth.x_m, 2) + std::pow(pose.pose().y_m() - truth.y_m, 2);
  all_errors_[k].sum_sq_m2 += e2;
  ++all_errors_[k].count;
  if (in_play_at(k, time_s)) {
    playing_errors_[k].sum_sq_m2 += e2;
    ++playing_errors_[k].count;
    if (!it->second.truth.robots[k].fallen) {
      upright_errors_[k].sum_sq_m2 += e2;
      ++upright_errors_[k].count;
    }
  }
}

void MatchJudge::on_ball(int robot, const msg::BallEstimate& ball,
                         const std::map<std::uint64_t, ImageInstant>& instants) {
  if (robot < 1 || robot > static_cast<int>(v_.robots.size())) return;
  const std::size_t k = static_cast<std::size_t>(robot - 1);
  const auto it = instants.find(ball.stamp_ns());
  if (it == instants.end()) return;
  RobotVerdict& r = v_.robots[k];
  ++r.ball_estimates_paired;
  if (!ball.known()) return;
  ++r.ball_known;
  const Eigen::Vector3d& b = it->second.truth.ball.position_m;
  ball_errors_[k].sum_sq_m2 += std::pow(ball.x_m() - b.x(), 2) + std::pow(ball.y_m() - b.y(), 2);
  ++ball_errors_[k].count;
}

MatchVerdict MatchJudge::verdict() const {
  MatchVerdict v = v_;
  for (std::size_t k = 0; k < v.robots.size(); ++k) {
    v.robots[k].rmse_m = rms(playing_errors_[k].sum_sq_m2, playing_errors_[k].count);
    v.robots[k].rmse_all_m = rms(all_errors_[k].sum_sq_m2, all_errors_[k].count);
    v.robots[k].ball_rmse_m = rms(ball_errors_[k].sum_sq_m2, ball_errors_[k].count);
    v.robots[k].rmse_upright_m = rms(upright_errors_[k].sum_sq_m2, upright_errors_[k].count);
  }
  return v;
}

}  // namespace naoloop::match_sim
