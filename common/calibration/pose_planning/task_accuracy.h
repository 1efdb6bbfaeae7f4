// The task-oriented accuracy figures live in the calibration core (calibration/task_accuracy.h),
// which uses them for its verdict; the planner and the benchmark use the same functions.
#pragma once

#include "calibration/core/task_accuracy.h"

namespace naoloop::pose_planning {

using calibration::ParamRow2;
using calibration::task_bounds;
using calibration::task_errors;
using calibration::task_sensitivity;
using calibration::TaskFigures;
using calibration::TaskSensitivity;

}  // namespace naoloop::pose_planning
