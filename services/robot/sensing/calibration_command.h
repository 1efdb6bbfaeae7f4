// What a calibration command (naoloop/calibration_command) does on a robot, and the status that
// answers it, for every backend that executes calibration poses (sim, lola):
//   MOVE_TO_POSE     the robot moves to the command's joint targets      -> MOVING "moving to pose"
//   ABORT / FINISH   the robot returns from the session (backend's way)  -> ABORTED / DONE, its reply
//   CAPTURE          nothing moves                                       -> MOVING "still moving" or
//                                                                           CAPTURING "holding still"
// A target the robot refuses (an exception) answers FAILED "command rejected: <why>".
#pragma once

#include <array>
#include <string>

#include "platform/dds/messages.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::sensing {

// The backend's robot as calibration commands move it; called with the backend's robot lock held.
class CalibrationPoses {
 public:
  // Each joint first to its target minus joint_approach_rad, then to the target (zeros: straight).
  virtual void move_to_pose(const std::array<double, robot::kNumJoints>& joint_target_rad,
                            const std::array<double, robot::kNumJoints>& joint_approach_rad) = 0;
  virtual void return_from_session() = 0;
  virtual bool pose_moving() const = 0;

 protected:
  ~CalibrationPoses() = default;
};

struct CalibrationReply {
  msg::CalibrationState state = msg::STATE_MOVING;
  std::string message;
  bool executed = false;  // false: the robot refused the command (state FAILED)
};

// Executes `command` on `robot`; `return_reply` says where ABORT and FINISH take the robot.
CalibrationReply execute_calibration_command(const msg::CalibrationCommand& command, CalibrationPoses& robot,
                                             const std::string& return_reply);

}  // namespace naoloop::sensing
