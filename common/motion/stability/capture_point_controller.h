// "ours": capture-point feedback on a linear inverted pendulum, with ankle and hip strategies and step
// adjustment, from what the robot measures (gyro, torso angles, foot pressure) and what the walking
// engine says (mode, support foot, phase).
//
// Model: the body as a linear inverted pendulum of height z0 (com_height_m) over the support ankle,
// omega = sqrt(g / z0). Its tilt from the reference is the torso angle error and its tilt rate the
// (low-pass filtered) gyro, so the capture point's offset from the ankle, as a tilt, is
//   xi_pitch = (theta_pitch - ref_pitch - b_pitch) + g_y / omega   (rad; g_y = filtered gyro_y)
//   xi_roll  = (theta_roll  - ref_roll  - b_roll)  + g_x / omega   (rad; g_x = filtered gyro_x)
//   g <- a g + (1 - a) gyro                                        (a = gyro_alpha)
//   b <- b + dt / tau (theta - ref - b)                            (tau = bias_time_constant_s; 0: b = 0)
// b is the lean the gait itself settles to (the walk leans forward with speed, a slope tilts the
// torso): the feedback answers departures from the steady gait, not the gait.
// and z0 * xi is the capture point in metres (forward / to the right of the ankle for xi > 0).
// Strategies (each offset clamped to +-max_offset_rad):
//   ankle   u_ankle_pitch = k_ap xi_pitch + d_ap g_y,  u_ankle_roll = k_ar xi_roll + d_ar g_x (the d terms
//           add damping beyond the pendulum's 1/omega share) on the support ankle(s) that
//           carry load (FSR total >= contact_kg; both when the FSRs read nothing): the centre of pressure
//           moves towards the capture point.
//   hip     u_hip_pitch = k_hp xi_pitch,  u_hip_roll = k_hr xi_roll on the same hip(s) (the upper body
//           is swung to trade angular momentum for CoM motion once the ankle saturates).
//   step    while walking, the swing foot's landing place moves towards the capture point:
//           step_forward_m = clamp(k_s z0 band(xi_pitch), +-max_step_forward_m)
//           step_left_m    = clamp(-k_s z0 band(xi_roll), +-max_step_left_m)
//           band(x) = x minus its part inside +-step_dead_band_rad (0 inside). The step is decided in
//           the first half of the step (phase < 0.5: the largest |value| so far is kept) and held for the
//           rest of it, so the foot lands at one place and the gait's own rocking moves no foot.
// Signs: pitch forward is positive and a positive ankle pitch offset tilts the torso back (as torso_p),
// a positive roll (left side up, falling to the right) asks for a positive ankle roll and a step to the
// right (negative step_left_m).
#pragma once

#include "motion/stability/balance_controller.h"

namespace naoloop::config {
class Fields;
}

namespace naoloop::stability {

struct CapturePointParameters {
  double com_height_m = 0.26;          // z0 of the pendulum
  double gyro_alpha = 0.5;             // weight of the previous filtered gyro
  double ankle_pitch_gain = 0.3;       // rad of ankle pitch per rad of xi_pitch
  double ankle_roll_gain = 0.2;        // rad of ankle roll per rad of xi_roll
  double ankle_pitch_rate_gain = 0.0;  // rad of ankle pitch per rad/s of filtered gyro_y
  double ankle_roll_rate_gain = 0.0;   // rad of ankle roll per rad/s of filtered gyro_x
  double hip_pitch_gain = 0.0;         // rad of hip pitch per rad of xi_pitch
  double hip_roll_gain = 0.0;          // rad of hip roll per rad of xi_roll
  double step_gain = 1.0;              // m of step per m of capture point offset
  double step_dead_band_rad = 0.06;    // xi inside this band moves no foot
  double max_step_forward_m = 0.06;
  double max_step_left_m = 0.0;       // (lateral steps: off, see README)
  double max_offset_rad = 0.2;        // clamp of each joint offset
  double contact_kg = 0.3;            // FSR total above which a foot counts as loaded
  double bias_time_constant_s = 0.0;  // tau of the steady-lean estimate b (0: no estimate)
};

// Reads an `ours:` section (the keys above); InputError on bad values.
CapturePointParameters load_capture_point_parameters(const config::Fields& section);

class CapturePointController final : public BalanceController {
 public:
  explicit CapturePointController(CapturePointParameters parameters = {}) : parameters_(parameters) {}
  std::string name() const override { return "ours"; }
  BalanceAdjustment update(const BalanceInput& input) override;
  void reset() override {
    filtered_x_ = filtered_y_ = bias_x_ = bias_y_ = 0.0;
    step_forward_m_ = step_left_m_ = last_phase_ = 0.0;
  }
  const CapturePointParameters& parameters() const { return parameters_; }

 private:
  CapturePointParameters parameters_;
  double filtered_x_ = 0.0, filtered_y_ = 0.0;
  double bias_x_ = 0.0, bias_y_ = 0.0;
  double step_forward_m_ = 0.0, step_left_m_ = 0.0;  // the current step's decision
  double last_phase_ = 0.0;
};

}  // namespace naoloop::stability
