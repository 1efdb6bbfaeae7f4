// Shared by `naoloop calibrate` and `naoloop demo`: loading and checking the pose plan, and the
// result table people read.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "calibration/settings.h"
#include "dds/messages.h"
#include "planning/pose_file.h"

namespace naoloop::cli {

// Plans every pose of the file; throws std::invalid_argument listing each unusable pose and why.
std::vector<planning::PlannedPose> load_pose_plan(const calibration::CalibrationSetup& setup,
                                                  const std::string& pose_file);

// parameter | estimate deg | std deg (| truth deg | error deg when truth is given, in the same order).
void print_result_table(std::ostream& out, const msg::CalibrationOffsets& result,
                        const std::vector<double>* truth_rad = nullptr);

}  // namespace naoloop::cli
