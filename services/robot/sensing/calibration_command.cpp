#include "robot/sensing/calibration_command.h"

#include <exception>

namespace naoloop::sensing {

CalibrationReply execute_calibration_command(const msg::CalibrationCommand& command, CalibrationPoses& robot,
                                             const std::string& return_reply) {
  CalibrationReply reply;
  try {
    switch (command.action()) {
      case msg::ACTION_MOVE_TO_POSE:
        robot.move_to_pose(command.joint_target_rad(), command.joint_approach_rad());
        reply.message = "moving to pose";
        break;
      case msg::ACTION_ABORT:
      case msg::ACTION_FINISH:
        robot.return_from_session();
        reply.state = command.action() == msg::ACTION_ABORT ? msg::STATE_ABORTED : msg::STATE_DONE;
        reply.message = return_reply;
        break;
      case msg::ACTION_CAPTURE:
        reply.state = robot.pose_moving() ? msg::STATE_MOVING : msg::STATE_CAPTURING;
        reply.message = robot.pose_moving() ? "still moving" : "holding still";
        break;
    }
    reply.executed = true;
  } catch (const std::exception& e) {
    reply.state = msg::STATE_FAILED;
    reply.message = std::string("command rejected: ") + e.what();
  }
  return reply;
}

}  // namespace naoloop::sensing
