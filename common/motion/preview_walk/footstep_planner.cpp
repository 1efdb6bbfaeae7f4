#include "motion/preview_walk/footstep_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naoloop::preview_walk {
namespace {

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string("footstep planner: ") + name +
                                " must be a positive number, not " + std::to_string(value));
}

void require_finite(double value, const char* name) {
  if (!std::isfinite(value))
    throw std::invalid_argument(std::string("footstep planner: the command's ") + name +
                                " is not a finite number");
}

// The leading foot's share of a sideways or turning motion: twice the command's, the other foot none.
double lead_share(double per_step, bool left_swings) {
  if (per_step > 0.0) return left_swings ? 2.0 * per_step : 0.0;
  if (per_step < 0.0) return left_swings ? 0.0 : 2.0 * per_step;
  return 0.0;
}

}  // namespace

FootstepPlanner::FootstepPlanner(StepLimits limits, GaitTiming timing) : limits_(limits), timing_(timing) {
  require_positive(limits_.max_forward_m, "max_forward_m");
  require_positive(limits_.max_backward_m, "max_backward_m");
  require_positive(limits_.max_left_m, "max_left_m");
  require_positive(limits_.max_turn_rad, "max_turn_rad");
  require_positive(limits_.max_change_m, "max_change_m");
  require_positive(timing_.step_s, "step_s");
  require_positive(timing_.double_support_s, "double_support_s");
  require_positive(timing_.stance_width_m, "stance_width_m");
  if (timing_.double_support_s >= timing_.step_s)
    throw std::invalid_argument("footstep planner: double_support_s must be shorter than step_s");
}

StancePose FootstepPlanner::moved(const StancePose& s, const StancePose& step) {
  const double c = std::cos(s.yaw_rad);
  const double n = std::sin(s.yaw_rad);
  return {s.x_m + c * step.x_m - n * step.y_m, s.y_m + n * step.x_m + c * step.y_m, s.yaw_rad + step.yaw_rad};
}

Eigen::Vector2d FootstepPlanner::foot_of(const StancePose& stance, bool left) const {
  const double half = (left ? 0.5 : -0.5) * timing_.stance_width_m;
  return {stance.x_m - std::sin(stance.yaw_rad) * half, stance.y_m + std::cos(stance.yaw_rad) * half};
}

StancePose FootstepPlanner::limited_step(const WalkCommand& command, const StancePose& previous,
                                         bool left_swings) const {
  StancePose step{command.forward_mps * timing_.step_s,
                  lead_share(command.left_mps * timing_.step_s, left_swings),
                  lead_share(command.turn_rad_s * timing_.step_s, left_swings)};
  const double max_x = step.x_m >= 0.0 ? limits_.max_forward_m : limits_.max_backward_m;
  const double size = std::pow(step.x_m / max_x, 2) + std::pow(step.y_m / limits_.max_left_m, 2) +
                      std::pow(step.yaw_rad / limits_.max_turn_rad, 2);
  if (size > 1.0) {
    const double scale = 1.0 / std::sqrt(size);
    step = {step.x_m * scale, step.y_m * scale, step.yaw_rad * scale};
  }
  step.x_m = std::clamp(step.x_m, previous.x_m - limits_.max_change_m, previous.x_m + limits_.max_change_m);
  return step;
}

FootstepPlan FootstepPlanner::plan(const StancePose& start, const WalkCommand& command, int steps,
                                   double start_s) const {
  require_finite(command.forward_mps, "forward_mps");
  require_finite(command.left_mps, "left_mps");
  require_finite(command.turn_rad_s, "turn_rad_s");
  if (steps < 1) throw std::invalid_argument("footstep planner: a plan needs at least one step");
  FootstepPlan plan;
  plan.double_support_s = timing_.double_support_s;
  plan.start_m = {start.x_m, start.y_m};
  // The right foot supports first unless the walk leads to the right.
  const bool right_leads = command.left_mps < 0.0 || (command.left_mps == 0.0 && command.turn_rad_s < 0.0);
  bool support_left = right_leads;
  plan.supports.push_back({foot_of(start, support_left), start_s});
  StancePose stance = start;
  StancePose previous;
  for (int i = 1; i <= steps; ++i) {
    const bool left_swings = !support_left;
    previous = limited_step(command, previous, left_swings);
    stance = moved(stance, previous);
    support_left = left_swings;
    plan.supports.push_back({foot_of(stance, support_left), start_s + i * timing_.step_s});
  }
  // The stop: the last swing foot comes down beside the last support.
  plan.end_s = plan.supports.back().start_s + timing_.step_s;
  plan.end_m = {stance.x_m, stance.y_m};
  return plan;
}

}  // namespace naoloop::preview_walk
