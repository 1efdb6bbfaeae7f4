#include "motion/walk/gait_step.h"

#include <algorithm>
#include <cmath>

namespace naoloop::walk {
namespace {

using stability::SupportFoot;

double towards(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

FootPlace& foot(FeetPlaces& feet, bool left) { return left ? feet.left : feet.right; }
const FootPlace& foot(const FeetPlaces& feet, bool left) { return left ? feet.left : feet.right; }

}  // namespace

double smooth_step(double s) { return 0.5 * (1.0 - std::cos(M_PI * std::clamp(s, 0.0, 1.0))); }

Speeds clamp_speeds(const Speeds& r, const WalkParameters& p) {
  return {std::clamp(r.forward_mps, -p.max_backward_mps, p.max_forward_mps),
          std::clamp(r.left_mps, -p.max_left_mps, p.max_left_mps),
          std::clamp(r.turn_rad_s, -p.max_turn_rad_s, p.max_turn_rad_s)};
}

Speeds accelerate(const Speeds& current, const Speeds& target, const WalkParameters& p) {
  return {towards(current.forward_mps, target.forward_mps, p.forward_accel_mps2 * p.period_s),
          towards(current.left_mps, target.left_mps, p.left_accel_mps2 * p.period_s),
          towards(current.turn_rad_s, target.turn_rad_s, p.turn_accel_rad_s2 * p.period_s)};
}

StepPlan plan_step(const FeetPlaces& start, SupportFoot support, const Speeds& speeds,
                   const WalkParameters& p) {
  StepPlan plan;
  plan.support = support;
  plan.start = start;
  const bool swing_left = support == SupportFoot::kRight;
  const double swing_side = swing_left ? 1.0 : -1.0;
  FootPlace& swing = foot(plan.end, swing_left);
  FootPlace& stance = foot(plan.end, !swing_left);
  // Forward: the torso moves S = v T; the swing foot lands S/2 ahead of the hip, the support foot
  // ends S/2 behind it.
  const double s = speeds.forward_mps * p.period_s;
  swing.x_m = 0.5 * s;
  stance.x_m = -0.5 * s;
  // Sideways and turning: the foot on the side of motion opens (steps out by d, the support foot ends
  // -d), the other one closes (both back to 0), so the feet never cross.
  const double d = speeds.left_mps * p.period_s;
  if (d * swing_side > 0.0) {
    swing.y_m = d;
    stance.y_m = -d;
  }
  const double a = speeds.turn_rad_s * p.period_s;
  if (a * swing_side > 0.0) {
    swing.yaw_rad = a;
    stance.yaw_rad = -a;
  }
  return plan;
}

FeetAtPhase feet_at_phase(const StepPlan& plan, double phase, const WalkParameters& p) {
  const double s = std::clamp(phase, 0.0, 1.0);
  const bool swing_left = plan.support == SupportFoot::kRight;
  const double linear = s, smooth = smooth_step(s);
  FeetAtPhase out;
  for (bool left : {true, false}) {
    const FootPlace& a = foot(plan.start, left);
    const FootPlace& b = foot(plan.end, left);
    FootPlace& now = foot(out.places, left);
    const double w = left == swing_left ? smooth : linear;  // support foot: constant torso speed
    now.x_m = a.x_m + (b.x_m - a.x_m) * w;
    now.y_m = a.y_m + (b.y_m - a.y_m) * w;
    now.yaw_rad = a.yaw_rad + (b.yaw_rad - a.yaw_rad) * smooth;  // one profile: yaws stay opposite
  }
  const double lift = p.step_height_m * 0.5 * (1.0 - std::cos(2.0 * M_PI * s));
  (swing_left ? out.left_lift_m : out.right_lift_m) = lift;
  out.sway_left_m = (swing_left ? -1.0 : 1.0) * p.hip_sway_m * std::sin(M_PI * s);
  return out;
}

}  // namespace naoloop::walk
