// The backlash parts of `naoloop demo --measure-backlash` and `naoloop calibrate --backlash`:
// the pose plan with its revisits from above, and the joints' play against the truth.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/core/backlash.h"
#include "calibration/core/ground_projection.h"
#include "calibration/pose_planning/pose_file.h"
#include "platform/dds/messages.h"

namespace naoloop::station {

// The plan followed by the poses the planner revisits from above (config/calibration/backlash.yaml
// extra_poses); prints which joints' play the plan can measure.
std::vector<pose_planning::PlannedPose> plan_with_backlash(
    const calibration::CalibrationSetup& setup, const std::vector<pose_planning::PlannedPose>& plan,
    std::ostream& out);

// [{joint, true_deg, estimated_deg, sigma_deg}] for the joints the result measured.
nlohmann::ordered_json backlash_json(const msg::CalibrationOffsets& result,
                                     const calibration::BacklashVector& truth);

// bench-accuracy --backlash-deg B: the joint estimate of offsets and plays against its Cramer-Rao bound
// (planning/backlash_benchmark.h), printed on `out`; returns its JSON and sets `ok` to whether both
// efficiencies (max RMS / bound) are at most `target_efficiency`.
nlohmann::ordered_json run_backlash_bench(const calibration::CalibrationSetup& setup,
                                          const calibration::CalibrationSettings& settings,
                                          const std::vector<pose_planning::CalibrationPose>& poses,
                                          double backlash_rad, int trials, unsigned seed, double noise_px,
                                          double joint_noise_rad, double target_efficiency, std::ostream& out,
                                          bool& ok);

}  // namespace naoloop::station
