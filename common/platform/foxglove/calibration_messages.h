// A calibration as Foxglove messages, for plots and logs without set-up:
// - naoloop/calibration_status -> naoloop.CalibrationProgress (state, samples done of total, the
//   fraction in 0..1) and foxglove.Log (the status's message, WARNING when it failed or aborted);
// - naoloop/calibration_result -> naoloop.CalibrationResiduals (RMS and maximum reprojection error,
//   the verdict, every parameter's estimate and standard deviation in degrees).
#pragma once

#include <string>

#include "calibration.h"

namespace naoloop::foxglove {

std::string progress_json(const msg::CalibrationStatus& status);
// Empty when the status carries no message.
std::string log_json(const msg::CalibrationStatus& status);
std::string residuals_json(const msg::CalibrationOffsets& result);

}  // namespace naoloop::foxglove
