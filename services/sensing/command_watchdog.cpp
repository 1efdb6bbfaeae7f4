#include "sensing/command_watchdog.h"

#include <algorithm>

namespace naoloop::sensing {

const char* command_state_name(CommandState state) {
  switch (state) {
    case CommandState::kWaitingForFirst:
      return "waiting for the first command";
    case CommandState::kFollowing:
      return "following commands";
    case CommandState::kHolding:
      return "holding the last pose";
    case CommandState::kRamping:
      return "lowering stiffness";
    case CommandState::kLimp:
      return "stiffness 0";
  }
  return "unknown";
}

CommandWatchdog::CommandWatchdog(WatchdogParameters parameters, double cycle_s)
    : parameters_(parameters), cycle_s_(cycle_s) {}

const JointTargets& CommandWatchdog::on_command(const JointTargets& command) {
  last_ = command;
  cycles_without_ = 0;
  state_ = CommandState::kFollowing;
  return last_;
}

JointTargets CommandWatchdog::on_no_command(const JointTargets& initial) {
  if (state_ == CommandState::kWaitingForFirst) return initial;
  ++cycles_without_;
  const double t = time_without_s();
  JointTargets out = last_;
  // A small tolerance keeps the boundaries on whole cycles despite the floating-point cycle length.
  constexpr double kEps = 1e-9;
  if (t <= parameters_.hold_s + kEps) {
    state_ = CommandState::kHolding;
    return out;
  }
  const double factor = parameters_.ramp_s > 0.0
                            ? std::clamp(1.0 - (t - parameters_.hold_s) / parameters_.ramp_s, 0.0, 1.0)
                            : 0.0;
  state_ = factor > kEps ? CommandState::kRamping : CommandState::kLimp;
  for (auto& s : out.stiffness) s = factor > kEps ? s * factor : 0.0;
  return out;
}

}  // namespace naoloop::sensing
