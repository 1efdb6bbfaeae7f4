// The judge of `naoloop demo --measure-backlash`: the test rig's truth in both backlash states, for
// the demo's comparison against what the station estimated. Only the demo reads the rig's truth
// file; the station never does.
#pragma once

#include <string>

#include "calibration/core/backlash.h"
#include "calibration/core/parameters.h"
#include "calibration/core/settings.h"

namespace naoloop::cli {

// Test rig only: the hidden offsets of the working stance's backlash state (state +1) or of the
// opposite one (-1): true = measured + offset - b * side with the simulated robot's own physics
// (calibration/rig/template_robot.h), upright, the head at the working stance's pitch.
calibration::ParamVector offsets_in_state(const calibration::CalibrationSetup& setup,
                                          const calibration::ParamVector& hidden_rad,
                                          const calibration::BacklashVector& backlash_rad, int state);

// Each joint's true half-width (wire joint of the parameter; HipYawPitch: LHipYawPitch) from the
// truth file's backlash_deg.
calibration::BacklashVector true_backlash(const std::string& truth_file);

}  // namespace naoloop::cli
