// "unsw": the balance feedback of rUNSWift's 2016 walk (the UNSW walk the report started from).
//
// Source: rUNSWift 2016 code release, github.com/UNSWComputing/rUNSWift-2016-release,
// robot/motion/generator/Walk2014Generator.cpp (file version of commit 629f59a, 2016-10-06):
// "7. Sagittal Balance", "7.5 Coronal Balance" and "10.4 Coronal Joints". Written again here from
// those equations:
//
//   f_y <- a f_y + (1 - a) gyro_y        (a = filter_alpha = 0.8; gyro in rad/s, torso frame)
//   f_x <- a f_x + (1 - a) gyro_x
//   u_pitch = f_y / divisor              (divisor = 25: rad of ankle pitch per rad/s)
//   u_roll  = f_x / divisor
//   walking:  u_pitch on the support foot's ankle pitch
//   kicking:  u_pitch on the support foot's ankle pitch, u_roll on its ankle roll
//   standing: u_pitch on both ankle pitches (no roll feedback)
// Signs: gyro_y > 0 is pitching forward; a positive ankle pitch offset tilts the torso back, so the
// feedback damps the fore-aft rocking (a D action on the torso angle; there is no angle term).
// The filter runs every cycle (also in the stand), as in the release; reset() zeroes it.
// Choices where the release differs from this engine: the release switches feedback off in its READY
// (crouch, not walking) option; this engine's stand is the report's "both ankles standing" case.
#pragma once

#include "motion/stability/balance_controller.h"

namespace naoloop::config {
class Fields;
}

namespace naoloop::stability {

struct UnswGyroParameters {
  double filter_alpha = 0.8;  // weight of the previous filtered value
  double divisor = 25.0;      // rad/s of filtered gyro per rad of ankle offset
};

// Reads an `unsw:` section (keys filter_alpha, divisor); InputError on bad values.
UnswGyroParameters load_unsw_gyro_parameters(const config::Fields& section);

class UnswGyroController final : public BalanceController {
 public:
  explicit UnswGyroController(UnswGyroParameters parameters = {}) : parameters_(parameters) {}
  std::string name() const override { return "unsw"; }
  BalanceAdjustment update(const BalanceInput& input) override;
  void reset() override { filtered_x_ = filtered_y_ = 0.0; }
  const UnswGyroParameters& parameters() const { return parameters_; }

 private:
  UnswGyroParameters parameters_;
  double filtered_x_ = 0.0, filtered_y_ = 0.0;
};

}  // namespace naoloop::stability
