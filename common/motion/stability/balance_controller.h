// The balance controller plug-in point of the walking engine.
//
// Each cycle the walking engine computes its open-loop joint targets, then asks a balance controller
// for joint-angle offsets (rad) added to them. A controller sees what the robot itself measures (gyro,
// torso angles as the inertial board computes them, foot pressure) and what the gait knows (mode,
// support foot, phase of the step, the torso angles it wants). It never sees ground truth.
//
// Conventions (shared with common/motion/walk and common/motion/physics):
//   torso frame   x forward, y left, z up.
//   torso_pitch_rad  positive = leaning forward (AngleY); torso_roll_rad positive = rotated about +x
//                 (left side up, AngleX). Errors are measured minus reference.
//   joint offsets  in the URDF/NAOqi sign convention: with the sole flat on the floor, a positive
//                 ankle pitch offset tilts the shank (and the torso above it) backwards, a positive
//                 ankle roll offset tilts it about -x.
//   fsr_kg        8 values, LoLA order: left foot front-left, front-right, rear-left, rear-right, then
//                 the right foot; kilograms.
//
// Controllers are small classes, one per file, with their equation and units at the top of the
// header and their gains from config/motion/balance.yaml (a section per controller, keyed by name).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace naoloop::stability {

enum class SupportFoot { kBoth, kLeft, kRight };
enum class MotionMode { kStand, kWalk, kKick };  // walking in place = kWalk at zero speed

const char* support_foot_name(SupportFoot foot);  // "both", "left", "right"
const char* motion_mode_name(MotionMode mode);    // "stand", "walk", "kick"

struct BalanceInput {
  double dt_s = 0.0;
  std::array<double, 3> gyro_rad_s{};                          // torso angular rate, torso frame
  double torso_roll_rad = 0.0, torso_pitch_rad = 0.0;          // measured (AngleX/AngleY)
  double reference_roll_rad = 0.0, reference_pitch_rad = 0.0;  // what the gait wants
  std::array<double, 8> fsr_kg{};
  MotionMode mode = MotionMode::kStand;
  SupportFoot support = SupportFoot::kBoth;
  double phase = 0.0;  // phase of the current step (or kick), 0..1
};

struct ControllerTerm {
  std::string name;
  double value = 0.0;
};

struct BalanceAdjustment {  // joint-angle offsets added to the gait's targets, rad
  double left_ankle_pitch_rad = 0, right_ankle_pitch_rad = 0;
  double left_ankle_roll_rad = 0, right_ankle_roll_rad = 0;
  double left_hip_pitch_rad = 0, right_hip_pitch_rad = 0;
  double left_hip_roll_rad = 0, right_hip_roll_rad = 0;
  std::vector<ControllerTerm> terms;  // what the controller computed (recorded on the stability state)
  // Step adjustment (for stepping strategies): added to the swing foot's landing place of the current
  // step, in the torso frame, metres. The engine applies it while walking; 0 keeps the gait's step.
  double step_forward_m = 0, step_left_m = 0;
};

class BalanceController {
 public:
  virtual ~BalanceController() = default;
  virtual std::string name() const = 0;
  virtual BalanceAdjustment update(const BalanceInput& input) = 0;
  virtual void reset() = 0;
};

// "none" and "torso_p" (a proportional torso-angle feedback to the ankles). Parameters come from
// config_path (empty: config/motion/balance.yaml), the section named like the controller; a missing
// section keeps the controller's defaults. Throws util::InputError for an unknown name (listing the
// known ones) or a bad file (naming the file and the field).
std::unique_ptr<BalanceController> make_balance_controller(const std::string& name,
                                                           const std::string& config_path = "");
std::vector<std::string> balance_controller_names();

}  // namespace naoloop::stability
