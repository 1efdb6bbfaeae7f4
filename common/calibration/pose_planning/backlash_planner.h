// Backlash in the pose plan: which joints' play a pose set can measure, and which poses a
// --measure-backlash session visits a second time with every joint approaching from above.
//
// Information (calibration/backlash.h): a sample's rows depend on joint j's play through
// -side_ij * (d r / d x_j), so with W_i J_i the sample's whitened Jacobian (planning/observability.h,
// nominal model, encoder noise settings.joint_sigma_rad) the Fisher information over the enabled
// parameters and the 13 half-widths is
//   F = sum_i [W_i J_i, -(W_i J_i)_q diag(side_i)]^T [ ... ]
// over the poses from below and the revisits from above. A joint's play is observable when its
// contact side spreads over the samples (observable_backlash()) and its Cramer-Rao bound
// sqrt((F^-1)_jj) is below a third of the wear threshold (so a play can be told from the threshold).
// The planner adds revisits greedily, each the pose that lowers the summed variance of the plays most
// (a weak prior of 1 deg on every play keeps F invertible before enough revisits).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "calibration/core/backlash.h"
#include "calibration/pose_planning/pose_file.h"

namespace naoloop::pose_planning {

struct BacklashPlan {
  std::vector<int> revisits;  // indices into the poses, in the order chosen
  calibration::BacklashMask observable{};
  calibration::BacklashVector bound_rad{};  // Cramer-Rao bound of each play with all revisits (NaN: none)
  std::vector<int> observable_after;        // joints observable after 1, 2, ... revisits
};

// `extra` revisits at most (0: every pose). Throws std::invalid_argument as nominal_samples().
BacklashPlan plan_backlash_revisits(const calibration::CalibrationSetup& setup,
                                    const calibration::CalibrationSettings& settings,
                                    const calibration::BacklashSettings& backlash,
                                    const std::vector<CalibrationPose>& poses, int extra);

// The Fisher information of `poses` (each from below) and `revisits` (indices, from above) at
// parameters `at`, over the enabled parameters (index order) then the 13 plays.
Eigen::MatrixXd backlash_information(const calibration::CalibrationSetup& setup,
                                     const calibration::CalibrationSettings& settings,
                                     const calibration::BacklashSettings& backlash,
                                     const std::vector<CalibrationPose>& poses,
                                     const std::vector<int>& revisits, const calibration::ParamVector& at);

// The plan followed by its revisits, each approached from above (PlannedPose::approach_sign -1).
std::vector<PlannedPose> with_backlash_revisits(const std::vector<PlannedPose>& plan,
                                                const BacklashPlan& revisits);

}  // namespace naoloop::pose_planning
