#include "localization/percept_sim/scripted_walk.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace naoloop::percept_sim {
namespace {

constexpr double kReachedM = 0.05;
constexpr double kReachedRad = 0.05;

void check(const WalkScript& s) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("walk " + s.name + ": " + what);
  };
  if (s.waypoints.empty()) fail("needs at least one waypoint");
  if (!(s.dt_s > 0.0 && s.dt_s <= 1.0)) fail("dt_s must be in (0, 1]");
  if (!(s.duration_s > 0.0 && s.duration_s <= 3600.0)) fail("duration_s must be in (0, 3600]");
  if (!(s.speed_mps > 0.0) || !(s.turn_rad_s > 0.0)) fail("speeds must be positive");
}

}  // namespace

std::vector<TruthSample> simulate_walk(const WalkScript& script) {
  check(script);
  std::vector<TruthSample> out;
  const auto steps = static_cast<int>(std::floor(script.duration_s / script.dt_s + 1e-9));
  out.reserve(static_cast<std::size_t>(steps) + 1);
  field::FieldPose pose = script.start;
  std::size_t target = 0;
  std::size_t next_kidnap = 0;
  out.push_back({0.0, pose, false});
  for (int i = 1; i <= steps; ++i) {
    const double t = i * script.dt_s;
    const field::FieldPose& goal = script.waypoints[target];
    const Eigen::Vector2d to_goal = goal.position_m() - pose.position_m();
    const double distance = to_goal.norm();
    const double step = std::min(distance, script.speed_mps * script.dt_s);
    const Eigen::Vector2d direction =
        distance > 1e-12 ? Eigen::Vector2d(to_goal / distance) : Eigen::Vector2d::Zero();
    const Eigen::Vector2d p = pose.position_m() + direction * step;
    const double wanted =
        distance > script.face_travel_m ? std::atan2(to_goal.y(), to_goal.x()) : goal.theta_rad;
    const double turn = std::clamp(field::wrap_angle_rad(wanted - pose.theta_rad),
                                   -script.turn_rad_s * script.dt_s, script.turn_rad_s * script.dt_s);
    pose = {p.x(), p.y(), field::wrap_angle_rad(pose.theta_rad + turn)};
    if ((goal.position_m() - pose.position_m()).norm() < kReachedM &&
        std::abs(field::wrap_angle_rad(goal.theta_rad - pose.theta_rad)) < kReachedRad) {
      target = (target + 1) % script.waypoints.size();
    }
    bool kidnapped = false;
    while (next_kidnap < script.kidnaps.size() && script.kidnaps[next_kidnap].t_s <= t + 1e-9) {
      pose = script.kidnaps[next_kidnap].to;
      kidnapped = true;
      ++next_kidnap;
    }
    out.push_back({t, pose, kidnapped});
  }
  return out;
}

}  // namespace naoloop::percept_sim
