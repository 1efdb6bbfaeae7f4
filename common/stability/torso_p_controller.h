// "torso_p": proportional feedback of the torso angle error to the support ankle(s).
//
//   e_pitch = torso_pitch - reference_pitch          (rad, positive = leaning forward too much)
//   e_roll  = torso_roll  - reference_roll           (rad)
//   u_pitch = clamp(pitch_gain * e_pitch, +-max_correction_rad)   added to the ankle pitch
//   u_roll  = clamp(roll_gain  * e_roll,  +-max_correction_rad)   added to the ankle roll
// on the support foot while walking or kicking, on both ankles when standing or in double support.
// With the sole on the floor a positive ankle pitch offset tilts the torso back and moves the centre
// of pressure towards the toes, so leaning forward is answered by pushing the torso back (likewise
// for roll). Gains are dimensionless (rad of ankle per rad of torso angle).
#pragma once

#include "stability/balance_controller.h"

namespace naoloop::config {
class Fields;
}

namespace naoloop::stability {

struct TorsoPParameters {
  double pitch_gain = 0.3;
  double roll_gain = 0.2;
  double max_correction_rad = 0.15;
};

// Reads a `torso_p:` section (keys pitch_gain, roll_gain, max_correction_rad); InputError on bad values.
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
