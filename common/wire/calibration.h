// Conversion between the wire type CalibrationOffsets and the stored RobotOffsets.
#pragma once

#include "dds/messages.h"
#include "offsets/robot_offsets.h"

namespace naoloop::dds {

msg::CalibrationOffsets to_message(const offsets::RobotOffsets& offsets);
// Validates; throws std::invalid_argument naming the problem.
offsets::RobotOffsets from_message(const msg::CalibrationOffsets& message);

}  // namespace naoloop::dds
