// Shared by `naoloop calibrate` and `naoloop demo`: loading and checking the pose plan, the
// result table people read, and the session's report (--report DIR).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "calibration/core/calibrator.h"
#include "calibration/core/settings.h"
#include "calibration/pose_planning/pose_file.h"
#include "calibration/report/calibration_report.h"
#include "calibration/station/calibration_session.h"
#include "platform/dds/messages.h"

namespace naoloop::station {

// Plans every pose of the file; throws std::invalid_argument listing each unusable pose and why.
std::vector<pose_planning::PlannedPose> load_pose_plan(const calibration::CalibrationSetup& setup,
                                                       const std::string& pose_file);

// parameter | estimate deg | std deg (| truth deg | error deg when truth is given, in the same order).
void print_result_table(std::ostream& out, const msg::CalibrationOffsets& result,
                        const std::vector<double>* truth_rad = nullptr);

// The wear list of a result from a session that measured backlash (named estimates "Backlash/J"):
// joint | play deg | std deg (| true deg | error/std with truth, wire-joint half-widths) | state, the
// joints above `threshold_rad` marked worn. Prints nothing for a result without backlash.
void print_backlash_table(std::ostream& out, const msg::CalibrationOffsets& result, double threshold_rad,
                          const calibration::BacklashVector* truth_rad = nullptr);
// The backlash estimates of a result message (estimated = false when it holds none).
calibration::BacklashReport backlash_from_message(const msg::CalibrationOffsets& result,
                                                  double threshold_rad);

// The solver's result as the report reads it: estimates and sigmas by parameter name (the named
// parameters are the estimated ones), rms, and the verdict with its reasons (split at "; ").
calibration::CalibrationResult result_from_message(const msg::CalibrationOffsets& result);

// Writes the report of a finished session into `dir`: its stored samples and images (from the
// session directory), the offsets the robot ran with before, and the result. `options` gives the
// extras (truth and ground figures in simulation); robot, session, before label and the feet
// placement (config/calibration/default.yaml, as the solver service's default) are filled in.
report::ReportFigures write_session_report(const std::string& dir, const calibration::CalibrationSetup& setup,
                                           const station::SessionOutcome& outcome,
                                           const std::string& robot_id, report::ReportOptions options = {});

}  // namespace naoloop::station
