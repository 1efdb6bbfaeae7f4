// Between the solver and the robots' offsets (the wire conversions are in common/calibration/wire).
#pragma once

#include <string>

#include "calibration/core/calibrator.h"
#include "calibration/offsets/robot_offsets.h"

namespace naoloop::station {

// A solver result as the offsets a robot applies (calibrated = raw + offset; the inertial offset is
// the negative of the ImuRoll/ImuPitch parameters, which are reading - true).
offsets::RobotOffsets to_robot_offsets(const calibration::CalibrationResult& result,
                                       const std::string& session_id, const std::string& station_id,
                                       std::uint32_t samples);

// The inverse of to_robot_offsets(): the calibration parameters of stored offsets (named
// parameters win over the per-joint arrays; RHipYawPitchDelta is only in the named ones).
calibration::ParamVector to_param_vector(const offsets::RobotOffsets& offsets);

}  // namespace naoloop::station
