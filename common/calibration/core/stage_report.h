// One solver stage's report (calibrator.h's StageReport) from its Ceres summary: every stage of
// calibrate() and of the backlash solve reports the same way.
#pragma once

#include <ceres/solver.h>

#include <string>

#include "calibration/core/calibrator.h"

namespace naoloop::calibration {

// `start`: which start the stage ran from (0: from zero offsets).
StageReport stage_report(const std::string& name, int start, const ceres::Solver::Summary& summary);

}  // namespace naoloop::calibration
