// Wire <-> domain for the calibration family (idl/calibration.idl):
//   CalibrationOffsets <-> offsets::RobotOffsets (what robots store and apply)
//   CalibrationSample   -> calibration::CalibrationSample (what the solver takes)
#pragma once

#include "calibration.h"
#include "calibration/core/samples.h"
#include "calibration/offsets/robot_offsets.h"

namespace naoloop::wire {

msg::CalibrationOffsets to_message(const offsets::RobotOffsets& offsets);
// Validates; throws std::invalid_argument naming the problem.
offsets::RobotOffsets from_message(const msg::CalibrationOffsets& message);

// A wire sample (raw joint angles, raw inertial angles, detected corners) as the solver's sample.
// Throws std::invalid_argument naming the field when a corner id or the image size does not fit the
// solver's int (above 2147483647).
calibration::CalibrationSample to_calibration_sample(const msg::CalibrationSample& sample);

}  // namespace naoloop::wire
