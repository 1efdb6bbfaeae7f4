#include "calibration/demo_truth.h"

#include "calibration/core/task_accuracy.h"
#include "calibration/rig/template_robot.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::cli {

namespace {

// The wire joint of a backlash joint's parameter (HipYawPitch: LHipYawPitch).
std::size_t wire_of(int joint) {
  const int param = calibration::kBacklashJointParams[joint];
  if (param == calibration::kHipYawPitch) return robot::index(robot::Joint::kLHipYawPitch);
  return *robot::joint_index(calibration::kParamNames[param]);
}

}  // namespace

calibration::ParamVector offsets_in_state(const calibration::CalibrationSetup& setup,
                                          const calibration::ParamVector& hidden_rad,
                                          const calibration::BacklashVector& backlash_rad, int state) {
  const calibration::CalibrationSettings settings = calibration::load_default_settings();
  const calibration::BacklashSettings backlash = calibration::default_backlash_settings();
  const auto sensitivity =
      calibration::task_sensitivity(setup, settings.feet, kinematics::CameraId::kTop, hidden_rad, {1.0});
  const double head_pitch = sensitivity.head_pitch_rad.empty() ? 0.0 : sensitivity.head_pitch_rad[0];
  calibration::ParamVector out = hidden_rad;
  for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
    const double approach = (state >= 0 ? 1.0 : -1.0) * backlash.working_approach[k];
    out[calibration::kBacklashJointParams[k]] -=
        rig::backlash_reading_error_rad(backlash_rad[k], wire_of(k), approach, 0.0, 0.0, head_pitch);
  }
  return out;
}

calibration::BacklashVector true_backlash(const std::string& truth_file) {
  const auto wire = rig::load_hidden_backlash(truth_file);
  calibration::BacklashVector out{};
  for (int k = 0; k < calibration::kNumBacklashJoints; ++k) out[k] = wire[wire_of(k)];
  return out;
}

}  // namespace naoloop::cli
