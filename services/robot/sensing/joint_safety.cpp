#include "robot/sensing/joint_safety.h"

#include <algorithm>
#include <cmath>

namespace naoloop::sensing {
namespace {

using robot::index;
using robot::Joint;

// A small tolerance keeps the phase boundaries on whole cycles despite the floating-point cycle.
constexpr double kEps = 1e-9;

}  // namespace

const char* safety_state_name(SafetyState state) {
  switch (state) {
    case SafetyState::kWaitingForFirst:
      return "waiting for the first command";
    case SafetyState::kFollowing:
      return "following commands";
    case SafetyState::kHolding:
      return "holding the last pose";
    case SafetyState::kCrouching:
      return "lowering to the crouch";
    case SafetyState::kRamping:
      return "lowering stiffness";
    case SafetyState::kLimp:
      return "stiffness 0";
  }
  return "unknown";
}

std::array<double, robot::kNumJoints> crouch_pose_rad() {
  std::array<double, robot::kNumJoints> q = robot::standing_pose_rad();  // arms at the sides, head straight
  // Hip + knee + ankle pitch sum to zero: the torso stays upright over the feet as it sinks.
  for (Joint hip : {Joint::kLHipPitch, Joint::kRHipPitch}) q[index(hip)] = -0.8;
  for (Joint knee : {Joint::kLKneePitch, Joint::kRKneePitch}) q[index(knee)] = 1.7;
  for (Joint ankle : {Joint::kLAnklePitch, Joint::kRAnklePitch}) q[index(ankle)] = -0.9;
  for (Joint j :
       {Joint::kLHipYawPitch, Joint::kLHipRoll, Joint::kRHipRoll, Joint::kLAnkleRoll, Joint::kRAnkleRoll})
    q[index(j)] = 0.0;
  return q;
}

JointTargets clamp_to_limits(const JointTargets& targets,
                             const std::array<double, robot::kNumJoints>& fallback_rad) {
  JointTargets out;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const auto limits = robot::joint_limits(static_cast<Joint>(i));
    const double q = std::isfinite(targets.position_rad[i]) ? targets.position_rad[i] : fallback_rad[i];
    out.position_rad[i] = std::clamp(q, limits.lower_rad, limits.upper_rad);
    const double s = std::isfinite(targets.stiffness[i]) ? targets.stiffness[i] : 0.0;
    out.stiffness[i] = std::clamp(s, 0.0, 1.0);
  }
  return out;
}

JointSafety::JointSafety(SafetyParameters parameters, double cycle_s, const JointTargets& initial)
    : parameters_(parameters), cycle_s_(cycle_s) {
  output_ = clamp_to_limits(initial, robot::standing_pose_rad());
}

void JointSafety::limit_towards(const JointTargets& wanted) {
  const double max_step = parameters_.max_speed_rad_s * cycle_s_;
  const double max_stiffness_step = parameters_.stiffness_rate_per_s * cycle_s_;
  bool limited = false;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const double delta = wanted.position_rad[i] - output_.position_rad[i];
    if (std::abs(delta) > max_step + kEps) limited = true;
    output_.position_rad[i] += std::clamp(delta, -max_step, max_step);
    output_.stiffness[i] +=
        std::clamp(wanted.stiffness[i] - output_.stiffness[i], -max_stiffness_step, max_stiffness_step);
  }
  if (limited) ++speed_limited_cycles_;
}

void JointSafety::start_crouch() {
  crouch_from_ = output_;
  crouch_cycles_ = 0;
  state_ = SafetyState::kCrouching;
}

JointTargets JointSafety::gap_targets() {
  ++crouch_cycles_;
  const double t = static_cast<double>(crouch_cycles_) * cycle_s_;
  const auto crouch = crouch_pose_rad();
  JointTargets out = crouch_from_;
  if (t <= parameters_.crouch_s + kEps && parameters_.crouch_s > 0.0) {
    const double f = std::clamp(t / parameters_.crouch_s, 0.0, 1.0);
    for (std::size_t i = 0; i < robot::kNumJoints; ++i)
      out.position_rad[i] = crouch_from_.position_rad[i] + f * (crouch[i] - crouch_from_.position_rad[i]);
    state_ = SafetyState::kCrouching;
    return out;
  }
  out.position_rad = crouch;
  const double factor = parameters_.ramp_s > 0.0
                            ? std::clamp(1.0 - (t - parameters_.crouch_s) / parameters_.ramp_s, 0.0, 1.0)
                            : 0.0;
  state_ = factor > kEps ? SafetyState::kRamping : SafetyState::kLimp;
  for (auto& s : out.stiffness) s = factor > kEps ? s * factor : 0.0;
  return out;
}

const JointTargets& JointSafety::step(const std::optional<JointTargets>& command) {
  if (shutting_down_) {
    if (state_ != SafetyState::kLimp) {
      const JointTargets wanted = gap_targets();
      const auto stiffness = wanted.stiffness;
      limit_towards(wanted);
      output_.stiffness = stiffness;  // the ramp down is the gap's own, not rate-limited
    }
    return output_;
  }
  if (command) {
    const JointTargets wanted = clamp_to_limits(*command, output_.position_rad);
    if (wanted.position_rad != command->position_rad) ++clamped_cycles_;
    state_ = SafetyState::kFollowing;
    cycles_without_ = 0;
    limit_towards(wanted);
    return output_;
  }
  if (state_ == SafetyState::kWaitingForFirst) return output_;
  ++cycles_without_;
  if (state_ == SafetyState::kLimp) return output_;
  if (time_without_s() <= parameters_.hold_s + kEps) {
    state_ = SafetyState::kHolding;
    return output_;
  }
  if (state_ == SafetyState::kFollowing || state_ == SafetyState::kHolding) start_crouch();
  const JointTargets wanted = gap_targets();
  limit_towards(wanted);
  output_.stiffness = wanted.stiffness;
  return output_;
}

void JointSafety::begin_shutdown() {
  if (shutting_down_) return;
  shutting_down_ = true;
  const bool stiff =
      std::any_of(output_.stiffness.begin(), output_.stiffness.end(), [](double s) { return s > 0.0; });
  if (!stiff) {
    state_ = SafetyState::kLimp;
    return;
  }
  if (state_ != SafetyState::kCrouching && state_ != SafetyState::kRamping) start_crouch();
}

bool JointSafety::shutdown_done() const { return shutting_down_ && state_ == SafetyState::kLimp; }

}  // namespace naoloop::sensing
