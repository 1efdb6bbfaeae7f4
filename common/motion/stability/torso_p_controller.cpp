#include "motion/stability/torso_p_controller.h"

#include <algorithm>

#include "platform/config/yaml_fields.h"

namespace naoloop::stability {

TorsoPParameters load_torso_p_parameters(const config::Fields& section) {
  section.allow_only({"pitch_gain", "roll_gain", "pitch_rate_gain", "roll_rate_gain", "max_correction_rad"});
  TorsoPParameters p;
  p.pitch_gain = section.number_or("pitch_gain", p.pitch_gain, config::Range::closed(0.0, 10.0));
  p.roll_gain = section.number_or("roll_gain", p.roll_gain, config::Range::closed(0.0, 10.0));
  p.pitch_rate_gain =
      section.number_or("pitch_rate_gain", p.pitch_rate_gain, config::Range::closed(0.0, 1.0));
  p.roll_rate_gain = section.number_or("roll_rate_gain", p.roll_rate_gain, config::Range::closed(0.0, 1.0));
  p.max_correction_rad =
      section.number_or("max_correction_rad", p.max_correction_rad, config::Range::closed(0.0, 1.0));
  return p;
}

BalanceAdjustment TorsoPController::update(const BalanceInput& input) {
  const double limit = parameters_.max_correction_rad;
  const double e_pitch = input.torso_pitch_rad - input.reference_pitch_rad;
  const double e_roll = input.torso_roll_rad - input.reference_roll_rad;
  const double u_pitch = std::clamp(
      parameters_.pitch_gain * e_pitch + parameters_.pitch_rate_gain * input.gyro_rad_s[1], -limit, limit);
  const double u_roll = std::clamp(
      parameters_.roll_gain * e_roll + parameters_.roll_rate_gain * input.gyro_rad_s[0], -limit, limit);

  BalanceAdjustment out;
  const bool left = input.support != SupportFoot::kRight || input.mode == MotionMode::kStand;
  const bool right = input.support != SupportFoot::kLeft || input.mode == MotionMode::kStand;
  if (left) {
    out.left_ankle_pitch_rad = u_pitch;
    out.left_ankle_roll_rad = u_roll;
  }
  if (right) {
    out.right_ankle_pitch_rad = u_pitch;
    out.right_ankle_roll_rad = u_roll;
  }
  out.terms = {{"pitch_error_rad", e_pitch},
               {"roll_error_rad", e_roll},
               {"ankle_pitch_rad", u_pitch},
               {"ankle_roll_rad", u_roll}};
  return out;
}

}  // namespace naoloop::stability
