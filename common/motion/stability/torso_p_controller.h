// "torso_p": proportional feedback of the torso angle error to the support ankle(s), with rate damping.
//
//   e_pitch = torso_pitch - reference_pitch          (rad, positive = leaning forward too much)
//   e_roll  = torso_roll  - reference_roll           (rad)
//   u_pitch = clamp(pitch_gain * e_pitch + pitch_rate_gain * gyro_y, +-max_correction_rad)  -> ankle pitch
//   u_roll  = clamp(roll_gain  * e_roll  + roll_rate_gain  * gyro_x, +-max_correction_rad)  -> ankle roll
// on the support foot while walking or kicking, on both ankles when standing or in double support.
// With the sole on the floor a positive ankle pitch offset tilts the torso back and moves the centre
// of pressure towards the toes, so leaning forward is answered by pushing the torso back (likewise
// for roll). Angle gains are dimensionless (rad of ankle per rad of torso angle), rate gains in
// rad per rad/s (gyro in the torso frame: +y = pitching forward, +x = rolling about +x).
// The rate terms are there because the angle term alone can destabilise the physics-simulated NAO: the
// measured AngleY lags (inertial filter, one cycle of delay, the servos), and a P loop on it pumps the
// robot's fore-aft rocking (about 1 Hz). With the first servo model (m-physics 5b823b6) pure P fell walking
// in place at every gain tried (0.05..0.3) and 0.04 of gyro damping fixed it; with the damped servo
// (ac84411) high gains (0.3 / 0.2) fall at 0.2 m/s and the shipped gains (config/motion/balance.yaml) are
// the ones that walked every scenario of tests/motion/walk. Set the rate gains to 0 for the pure P
// controller.
#pragma once

#include "motion/stability/balance_controller.h"

namespace naoloop::config {
class Fields;
}

namespace naoloop::stability {

struct TorsoPParameters {
  double pitch_gain = 0.1;
  double roll_gain = 0.05;
  double pitch_rate_gain = 0.02;
  double roll_rate_gain = 0.0;
  double max_correction_rad = 0.15;
};

// Reads a `torso_p:` section (keys pitch_gain, roll_gain, pitch_rate_gain,
// roll_rate_gain, max_correction_rad); InputError on bad values.
TorsoPParameters load_torso_p_parameters(const config::Fields& section);

class TorsoPController final : public BalanceController {
 public:
  explicit TorsoPController(TorsoPParameters parameters = {}) : parameters_(parameters) {}
  std::string name() const override { return "torso_p"; }
  BalanceAdjustment update(const BalanceInput& input) override;
  void reset() override {}
  const TorsoPParameters& parameters() const { return parameters_; }

 private:
  TorsoPParameters parameters_;
};

}  // namespace naoloop::stability
