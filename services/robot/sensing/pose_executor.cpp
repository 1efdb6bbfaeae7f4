#include "robot/sensing/pose_executor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naoloop::sensing {

PoseExecutor::PoseExecutor(PoseExecutorParameters parameters, double cycle_s)
    : parameters_(parameters), cycle_s_(cycle_s) {}

void PoseExecutor::move_to(const std::array<double, robot::kNumJoints>& target_rad,
                           const std::array<double, robot::kNumJoints>& from_rad,
                           const std::array<double, robot::kNumJoints>& approach_rad) {
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    if (!std::isfinite(target_rad[i])) {
      throw std::invalid_argument("joint target " + std::string(robot::kJointNames[i]) + " is not finite");
    }
    if (!std::isfinite(approach_rad[i])) {
      throw std::invalid_argument("joint approach " + std::string(robot::kJointNames[i]) + " is not finite");
    }
  }
  if (!active_) current_ = from_rad;
  target_ = target_rad;
  via_pending_ = false;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    via_[i] = target_rad[i] - approach_rad[i];
    via_pending_ = via_pending_ || approach_rad[i] != 0.0;
  }
  active_ = true;
  settled_ = false;
  arrived_cycles_ = 0;
  window_.clear();
}

JointTargets PoseExecutor::step(const std::array<double, robot::kNumJoints>& measured_rad) {
  bool arrived = true;
  const std::array<double, robot::kNumJoints>& goal = via_pending_ ? via_ : target_;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const bool head =
        i == robot::index(robot::Joint::kHeadYaw) || i == robot::index(robot::Joint::kHeadPitch);
    const double max_step = (head ? parameters_.head_speed_rad_s : parameters_.body_speed_rad_s) * cycle_s_;
    current_[i] += std::clamp(goal[i] - current_[i], -max_step, max_step);
    if (std::abs(goal[i] - current_[i]) > 1e-12) arrived = false;
  }
  if (arrived && via_pending_) {  // through the approach point: on to the target, no settling
    via_pending_ = false;
    arrived = false;
  }
  arrived_cycles_ = arrived ? arrived_cycles_ + 1 : 0;
  const auto window_cycles =
      static_cast<std::size_t>(std::ceil(parameters_.steady_window_s / cycle_s_ - 1e-9));
  window_.push_back(measured_rad);
  while (window_.size() > window_cycles) window_.pop_front();
  if (!settled_ && static_cast<double>(arrived_cycles_) * cycle_s_ >= parameters_.settle_s - 1e-9 &&
      window_.size() == window_cycles) {
    bool steady = true;
    for (std::size_t i = 0; i < robot::kNumJoints && steady; ++i) {
      double lo = window_.front()[i], hi = lo;
      for (const auto& q : window_) {
        lo = std::min(lo, q[i]);
        hi = std::max(hi, q[i]);
      }
      steady = hi - lo <= parameters_.steady_rad;
    }
    settled_ = steady;
  }
  JointTargets out;
  out.position_rad = current_;
  out.stiffness.fill(1.0);
  return out;
}

}  // namespace naoloop::sensing
