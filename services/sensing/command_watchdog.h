// What the robot does when joint commands stop arriving (the sensing service's physics backend).
//
// Each cycle the watchdog is told whether a new command arrived. Until the first command it is not
// armed: the robot holds the pose it was put down in, at stiffness 1. Once armed, the cycles without
// a new command count up (cycles x cycle_s = time without commands, t):
//   t <= hold_s                 hold: the last command as it was (a late command or two is harmless)
//   hold_s < t < hold_s+ramp_s  ramp: the last targets, stiffness = last stiffness x (1 - (t-hold_s)/ramp_s)
//   t >= hold_s + ramp_s        limp: stiffness 0 (the NAO sinks onto its knees instead of falling
//                               stiff-legged)
// A new command ends any of these at once (it carries its own stiffness).
// Defaults: hold 0.3 s (25 cycles at 83.3 Hz), ramp 1.0 s. Time counts in cycles, so lockstep runs
// behave the same as real-time ones.
#pragma once

#include <array>
#include <cstdint>

#include "robot/nao_joints.h"

namespace naoloop::sensing {

struct WatchdogParameters {
  double hold_s = 0.3;  // hold the last command this long
  double ramp_s = 1.0;  // then lower stiffness linearly to 0 over this long
};

enum class CommandState { kWaitingForFirst, kFollowing, kHolding, kRamping, kLimp };
const char* command_state_name(CommandState state);

struct JointTargets {
  std::array<double, robot::kNumJoints> position_rad{};
  std::array<double, robot::kNumJoints> stiffness{};
};

class CommandWatchdog {
 public:
  CommandWatchdog(WatchdogParameters parameters, double cycle_s);

  // A new command this cycle; returns what to apply (the command itself).
  const JointTargets& on_command(const JointTargets& command);
  // No new command this cycle; returns what to apply (see above). Before the first command:
  // `initial` unchanged.
  JointTargets on_no_command(const JointTargets& initial);

  CommandState state() const { return state_; }
  // Seconds without a command (0 while following).
  double time_without_s() const { return static_cast<double>(cycles_without_) * cycle_s_; }
  const WatchdogParameters& parameters() const { return parameters_; }

 private:
  WatchdogParameters parameters_;
  double cycle_s_;
  CommandState state_ = CommandState::kWaitingForFirst;
  std::uint64_t cycles_without_ = 0;
  JointTargets last_;
};

}  // namespace naoloop::sensing
