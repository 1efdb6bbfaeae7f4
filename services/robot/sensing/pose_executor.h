// The calibration command executor of the LoLA backend: moves the joints to the poses the station
// commands, at the calibration's joint speeds (through an approach point first, when commanded so),
// and says when the robot has settled there.
//
// step() is called every cycle with the measured angles and returns this cycle's targets; they go
// through the one safety path (joint_safety.h) like every other command. Settled: the targets have
// arrived, at least settle_s ago, and every joint's reading moved less than steady_rad over the last
// steady_window_s (the body's sway after a motion has died down).
// Speeds as the calibration template's robot (common/calibration/rig): legs and arms 0.6 rad/s, head 1.2
// rad/s.
#pragma once

#include <array>
#include <cstdint>
#include <deque>

#include "platform/robot/nao_joints.h"
#include "robot/sensing/joint_safety.h"

namespace naoloop::sensing {

struct PoseExecutorParameters {
  double body_speed_rad_s = 0.6;
  double head_speed_rad_s = 1.2;
  double settle_s = 0.6;
  double steady_window_s = 0.25;
  double steady_rad = 0.0044;  // 0.25 deg: three steps of the 12-bit encoder
};

class PoseExecutor {
 public:
  PoseExecutor(PoseExecutorParameters parameters, double cycle_s);

  // A new pose (measured angles, wire order); throws std::invalid_argument naming a joint whose
  // target is not finite. Starts from `from_rad` (the targets sent last) the first time.
  // approach_rad: each joint goes first to its target minus this, then on to the target without
  // settling between (the gears' backlash rests on that side); zeros: straight.
  void move_to(const std::array<double, robot::kNumJoints>& target_rad,
               const std::array<double, robot::kNumJoints>& from_rad,
               const std::array<double, robot::kNumJoints>& approach_rad = {});
  // Ends the session: no more targets from here (the joint commands of the motion loop, if any,
  // take over).
  void release() { active_ = false; }
  bool active() const { return active_; }

  // This cycle's targets (stiffness 1), given the measured angles.
  JointTargets step(const std::array<double, robot::kNumJoints>& measured_rad);
  bool moving() const { return !settled_; }

 private:
  PoseExecutorParameters parameters_;
  double cycle_s_;
  bool active_ = false;
  bool settled_ = true;
  std::array<double, robot::kNumJoints> target_{};
  std::array<double, robot::kNumJoints> via_{};  // on the way to target_ while via_pending_
  bool via_pending_ = false;
  std::array<double, robot::kNumJoints> current_{};
  std::uint64_t arrived_cycles_ = 0;
  std::deque<std::array<double, robot::kNumJoints>> window_;
};

}  // namespace naoloop::sensing
