#include "motion/stability/capture_point_controller.h"

#include <algorithm>
#include <cmath>

#include "motion/stability/support_ankles.h"
#include "platform/config/yaml_fields.h"

namespace naoloop::stability {
namespace {

constexpr double kGravityM_S2 = 9.81;

double outside_band(double x, double band) { return x - crop(x, -band, band); }

}  // namespace

CapturePointParameters load_capture_point_parameters(const config::Fields& section) {
  section.allow_only({"com_height_m", "gyro_alpha", "ankle_pitch_gain", "ankle_roll_gain", "hip_pitch_gain",
                      "hip_roll_gain", "step_gain", "step_dead_band_rad", "max_step_forward_m",
                      "max_step_left_m", "max_offset_rad", "contact_kg", "bias_time_constant_s",
                      "ankle_pitch_rate_gain", "ankle_roll_rate_gain"});
  CapturePointParameters p;
  p.com_height_m = section.number_or("com_height_m", p.com_height_m, config::Range::closed(0.05, 1.0));
  p.gyro_alpha = section.number_or("gyro_alpha", p.gyro_alpha, config::Range::closed(0.0, 0.999));
  const config::Range gain = config::Range::closed(-10.0, 10.0);
  p.ankle_pitch_gain = section.number_or("ankle_pitch_gain", p.ankle_pitch_gain, gain);
  p.ankle_roll_gain = section.number_or("ankle_roll_gain", p.ankle_roll_gain, gain);
  p.ankle_pitch_rate_gain = section.number_or("ankle_pitch_rate_gain", p.ankle_pitch_rate_gain, gain);
  p.ankle_roll_rate_gain = section.number_or("ankle_roll_rate_gain", p.ankle_roll_rate_gain, gain);
  p.hip_pitch_gain = section.number_or("hip_pitch_gain", p.hip_pitch_gain, gain);
  p.hip_roll_gain = section.number_or("hip_roll_gain", p.hip_roll_gain, gain);
  p.step_gain = section.number_or("step_gain", p.step_gain, gain);
  p.step_dead_band_rad =
      section.number_or("step_dead_band_rad", p.step_dead_band_rad, config::Range::closed(0.0, 1.0));
  p.max_step_forward_m =
      section.number_or("max_step_forward_m", p.max_step_forward_m, config::Range::closed(0.0, 0.2));
  p.max_step_left_m =
      section.number_or("max_step_left_m", p.max_step_left_m, config::Range::closed(0.0, 0.1));
  p.max_offset_rad = section.number_or("max_offset_rad", p.max_offset_rad, config::Range::closed(0.0, 1.0));
  p.contact_kg = section.number_or("contact_kg", p.contact_kg, config::Range::closed(0.0, 10.0));
  p.bias_time_constant_s =
      section.number_or("bias_time_constant_s", p.bias_time_constant_s, config::Range::closed(0.0, 100.0));
  return p;
}

BalanceAdjustment CapturePointController::update(const BalanceInput& input) {
  const CapturePointParameters& p = parameters_;
  filtered_y_ = p.gyro_alpha * filtered_y_ + (1.0 - p.gyro_alpha) * input.gyro_rad_s[1];
  filtered_x_ = p.gyro_alpha * filtered_x_ + (1.0 - p.gyro_alpha) * input.gyro_rad_s[0];
  const double omega_rad_s = std::sqrt(kGravityM_S2 / p.com_height_m);
  const double e_pitch = input.torso_pitch_rad - input.reference_pitch_rad;
  const double e_roll = input.torso_roll_rad - input.reference_roll_rad;
  if (p.bias_time_constant_s > 0) {
    const double k = std::min(1.0, input.dt_s / p.bias_time_constant_s);
    bias_y_ += k * (e_pitch - bias_y_);
    bias_x_ += k * (e_roll - bias_x_);
  }
  const double xi_pitch = (e_pitch - bias_y_) + filtered_y_ / omega_rad_s;
  const double xi_roll = (e_roll - bias_x_) + filtered_x_ / omega_rad_s;
  const double limit = p.max_offset_rad;
  const double ankle_pitch =
      crop(p.ankle_pitch_gain * xi_pitch + p.ankle_pitch_rate_gain * filtered_y_, -limit, limit);
  const double ankle_roll =
      crop(p.ankle_roll_gain * xi_roll + p.ankle_roll_rate_gain * filtered_x_, -limit, limit);
  const double hip_pitch = crop(p.hip_pitch_gain * xi_pitch, -limit, limit);
  const double hip_roll = crop(p.hip_roll_gain * xi_roll, -limit, limit);

  // Feet that carry load; with no pressure data at all, trust the engine's support foot.
  const auto& f = input.fsr_kg;
  const double left_kg = f[0] + f[1] + f[2] + f[3], right_kg = f[4] + f[5] + f[6] + f[7];
  AnkleSelection feet = support_ankles(input.mode, input.support);
  if (left_kg + right_kg >= p.contact_kg) {
    const AnkleSelection loaded{left_kg >= p.contact_kg, right_kg >= p.contact_kg};
    if (feet.left && feet.right) {
      feet = loaded.left || loaded.right ? loaded : feet;
    } else if (feet.left && !loaded.left && loaded.right) {
      feet = {false, true};  // the engine's swing foot already took the load
    } else if (feet.right && !loaded.right && loaded.left) {
      feet = {true, false};
    }
  }

  BalanceAdjustment out;
  if (feet.left) {
    out.left_ankle_pitch_rad = ankle_pitch;
    out.left_ankle_roll_rad = ankle_roll;
    out.left_hip_pitch_rad = hip_pitch;
    out.left_hip_roll_rad = hip_roll;
  }
  if (feet.right) {
    out.right_ankle_pitch_rad = ankle_pitch;
    out.right_ankle_roll_rad = ankle_roll;
    out.right_hip_pitch_rad = hip_pitch;
    out.right_hip_roll_rad = hip_roll;
  }
  if (input.mode == MotionMode::kWalk) {
    if (input.phase < last_phase_) step_forward_m_ = step_left_m_ = 0.0;  // a new step
    if (input.phase < 0.5) {
      const double forward = crop(p.step_gain * p.com_height_m * outside_band(xi_pitch, p.step_dead_band_rad),
                                  -p.max_step_forward_m, p.max_step_forward_m);
      const double left = crop(-p.step_gain * p.com_height_m * outside_band(xi_roll, p.step_dead_band_rad),
                               -p.max_step_left_m, p.max_step_left_m);
      if (std::abs(forward) > std::abs(step_forward_m_)) step_forward_m_ = forward;
      if (std::abs(left) > std::abs(step_left_m_)) step_left_m_ = left;
    }
    out.step_forward_m = step_forward_m_;
    out.step_left_m = step_left_m_;
  } else {
    step_forward_m_ = step_left_m_ = 0.0;
  }
  last_phase_ = input.mode == MotionMode::kWalk ? input.phase : 0.0;
  out.terms = {{"xi_pitch_rad", xi_pitch},
               {"xi_roll_rad", xi_roll},
               {"ankle_pitch_rad", ankle_pitch},
               {"ankle_roll_rad", ankle_roll},
               {"step_forward_m", out.step_forward_m},
               {"step_left_m", out.step_left_m}};
  return out;
}

}  // namespace naoloop::stability
