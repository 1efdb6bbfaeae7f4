// "mrl": the PID with a dead band of the MRL-SPL Team Research Report 2017, section 1.2 (the code
// excerpt patched into the UNSW walk), written as the excerpt states it:
//
//   sagittal  e_y    = theta_y_ref - theta_y            (theta_y = AngleY, rad; the reference is 0 in
//             edot_y = 0 - gyro_y                        the excerpt, here the gait's reference, which
//                                                        walk.yaml ships as 0)
//             history_y.push_front(crop(e_y, MinThetaY, MaxThetaY))
//             u_pitch = YP (e_y - 0.93 crop(e_y, -0.09, 0.09)) + YI sum(history_y) 0.01 + YD edot_y
//   coronal   e_x    = theta_x_ref - theta_x,  edot_x = 0 - gyro_x
//             history_x.push_front(e_x)                  (not cropped, as in the excerpt)
//             u_roll  = XP (e_x - 0.6 crop(e_x, -0.09, 0.09)) + XI sum(history_x) 0.01
//                       + XD (edot_x + 2 crop(edot_x, -0, 0))   (= XD edot_x: the crop is to [0, 0])
// So inside the dead band |e| <= 0.09 rad the proportional gain is 0.07 YP (0.4 XP), outside it YP (XP)
// with the band's share taken off; the 0.01 is the report's 100 Hz cycle (kept as a constant factor, as in
// the excerpt, whatever the cycle here).
//
// What the excerpt leaves open, chosen as the UNSW walk does (unsw_gyro_controller.h):
//   where the output goes: u_pitch replaces the UNSW walk's balanceAdjustment (support ankle pitch while
//     walking or kicking, both ankles standing); u_roll replaces its coronalBalanceAdjustment (support ankle
//     roll, during a kick only).
//   history length: `history_length` cycles (a bounded buffer: the newest kept, the oldest dropped;
//     shipped 50 = 0.5 s at 100 Hz). reset() empties both histories.
//   gains: signed as in the formula. Because e = ref - measured and the UNSW walk's ankle feedback is +gyro,
//     the gains that stabilise are negative (YD = -1/25 reproduces the UNSW D action without its filter).
//     The shipped values come from `naoloop tune-balance` (config/motion/balance.yaml says which run).
#pragma once

#include <deque>

#include "motion/stability/balance_controller.h"

namespace naoloop::config {
class Fields;
}

namespace naoloop::stability {

struct MrlPidParameters {
  double yp = -0.5, yi = 0.0, yd = -0.04;  // sagittal gains (rad per rad, per rad*s, per rad/s)
  double xp = -0.5, xi = 0.0, xd = -0.04;  // coronal gains
  double min_theta_y_rad = -0.1;           // MinThetaY: crop of the sagittal history entries
  double max_theta_y_rad = 0.1;            // MaxThetaY
  int history_length = 50;                 // entries kept in each history
};

// Constants of the excerpt (not parameters).
inline constexpr double kMrlDeadBandRad = 0.09;       // theBound
inline constexpr double kMrlRateDeadBandRad_S = 0.0;  // theOtherBound
inline constexpr double kMrlSagittalBandShare = 0.93;
inline constexpr double kMrlCoronalBandShare = 0.6;
inline constexpr double kMrlHistoryFactor = 0.01;

// Reads an `mrl:` section (keys yp yi yd xp xi xd min_theta_y_rad max_theta_y_rad history_length).
MrlPidParameters load_mrl_pid_parameters(const config::Fields& section);

class MrlPidController final : public BalanceController {
 public:
  explicit MrlPidController(MrlPidParameters parameters = {}) : parameters_(parameters) {}
  std::string name() const override { return "mrl"; }
  BalanceAdjustment update(const BalanceInput& input) override;
  void reset() override {
    history_y_.clear();
    history_x_.clear();
    sum_y_ = sum_x_ = 0.0;
  }
  const MrlPidParameters& parameters() const { return parameters_; }

 private:
  void push(std::deque<double>& history, double& sum, double value) const;

  MrlPidParameters parameters_;
  std::deque<double> history_y_, history_x_;
  double sum_y_ = 0.0, sum_x_ = 0.0;
};

}  // namespace naoloop::stability
