// The one safety path between every joint-command source (the calibration executor's poses, the
// motion loop's joint commands) and every backend that moves joints (physics, lola; the sim
// backend's template robot takes its poses clamped by clamp_to_limits()).
//
// Each cycle step() is given the new command of this cycle, if one arrived, and returns what the
// joints are sent. Time counts in cycles (cycles x cycle_s), so lockstep runs behave as real-time
// ones. In every state the output is:
//   clamped   each target within the joint's limits (robot::joint_limits), stiffness within 0..1
//   speed     each target moves at most max_speed_rad_s x cycle_s from the previous output
//   stiffness each stiffness changes at most stiffness_rate_per_s x cycle_s per cycle (a ramp up at
//             start and after a limp phase, a ramp down when a command lowers it)
// States (t = time since the last command):
//   waiting   before the first command: the pose and stiffness given at start, unchanged
//   following a command this cycle: it, limited as above
//   holding   t <= hold_s: the last output again (a late command or two is harmless)
//   crouching hold_s < t <= hold_s + crouch_s: the targets move linearly from the held pose to the
//             safe crouch (crouch_pose_rad) over crouch_s, stiffness kept
//   ramping   then stiffness falls linearly to 0 over ramp_s, the crouch kept
//   limp      stiffness 0
// A new command ends holding, crouching, ramping and limp at once (from limp the stiffness ramps
// up again at stiffness_rate_per_s). begin_shutdown() (SIGTERM) starts crouching at once and
// ignores commands from then on; shutdown_done() is true once limp, when the loop may end.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "platform/robot/nao_joints.h"

namespace naoloop::sensing {

struct JointTargets {
  std::array<double, robot::kNumJoints> position_rad{};
  std::array<double, robot::kNumJoints> stiffness{};
};

struct SafetyParameters {
  double hold_s = 0.3;                // hold the last command this long (25 cycles at 83.3 Hz)
  double crouch_s = 1.0;              // then move to the crouch over this long
  double ramp_s = 1.0;                // then lower stiffness to 0 over this long
  double max_speed_rad_s = 4.0;       // per joint, any state
  double stiffness_rate_per_s = 2.0;  // 0 -> 1 in 0.5 s
};

enum class SafetyState { kWaitingForFirst, kFollowing, kHolding, kCrouching, kRamping, kLimp };
const char* safety_state_name(SafetyState state);

// The safe crouch: knees bent, torso upright over the feet, arms at the sides, head straight.
std::array<double, robot::kNumJoints> crouch_pose_rad();

// Targets within the joints' limits and stiffness within 0..1; a target that is not finite
// becomes the joint's previous target `fallback_rad`.
JointTargets clamp_to_limits(const JointTargets& targets,
                             const std::array<double, robot::kNumJoints>& fallback_rad);

class JointSafety {
 public:
  // `initial`: what the joints hold at start (the pose read from the robot, or the pose it was
  // put down in) and their stiffness.
  JointSafety(SafetyParameters parameters, double cycle_s, const JointTargets& initial);

  // One cycle: `command` if one arrived this cycle. Returns what to send.
  const JointTargets& step(const std::optional<JointTargets>& command);

  // SIGTERM: crouch, then stiffness to 0; commands are ignored from now on.
  void begin_shutdown();
  bool shutting_down() const { return shutting_down_; }
  // After begin_shutdown(): true once limp (or at once when nothing was stiff).
  bool shutdown_done() const;

  SafetyState state() const { return state_; }
  const JointTargets& output() const { return output_; }
  // Seconds without a command (0 while following).
  double time_without_s() const { return static_cast<double>(cycles_without_) * cycle_s_; }
  const SafetyParameters& parameters() const { return parameters_; }
  // Cycles in which a target was clamped to a limit / held back by the speed limit.
  std::uint64_t clamped_cycles() const { return clamped_cycles_; }
  std::uint64_t speed_limited_cycles() const { return speed_limited_cycles_; }

 private:
  void start_crouch();
  JointTargets gap_targets();
  void limit_towards(const JointTargets& wanted);

  SafetyParameters parameters_;
  double cycle_s_;
  SafetyState state_ = SafetyState::kWaitingForFirst;
  bool shutting_down_ = false;
  std::uint64_t cycles_without_ = 0;
  std::uint64_t crouch_cycles_ = 0;  // cycles since the crouch began
  JointTargets output_;
  JointTargets crouch_from_;
  std::uint64_t clamped_cycles_ = 0;
  std::uint64_t speed_limited_cycles_ = 0;
};

}  // namespace naoloop::sensing
