#include "team/core/travel_cost.h"

#include <algorithm>
#include <cmath>

namespace naoloop::team {
namespace {

double wrap_rad(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

double trapezoid_time_s(double distance_m, double max_speed_mps, double acceleration_mps2) {
  const double d = std::max(0.0, distance_m);
  if (d >= max_speed_mps * max_speed_mps / acceleration_mps2) {
    return d / max_speed_mps + max_speed_mps / acceleration_mps2;
  }
  return 2.0 * std::sqrt(d / acceleration_mps2);
}

double travel_time_s(const TeammateState& robot, double x_m, double y_m, const TravelCostParameters& p) {
  const double dx = x_m - robot.pose.x_m;
  const double dy = y_m - robot.pose.y_m;
  const double d = std::hypot(dx, dy);
  double t = trapezoid_time_s(d + p.pose_std_weight * std::max(0.0, robot.pose_std_m), p.max_speed_mps,
                              p.acceleration_mps2);
  if (d > p.turn_distance_m)
    t += std::abs(wrap_rad(std::atan2(dy, dx) - robot.pose.theta_rad)) / p.turn_speed_rad_s;
  if (robot.fallen) t += p.fallen_penalty_s;
  return t;
}

}  // namespace naoloop::team
