// The issue-13 controllers (unsw, mrl, ours): outputs equal hand-computed values for given inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/stability/balance_controller.h"
#include "motion/stability/capture_point_controller.h"
#include "motion/stability/mrl_pid_controller.h"
#include "motion/stability/unsw_gyro_controller.h"

namespace naoloop::stability {
namespace {

BalanceInput input(MotionMode mode, SupportFoot support, double pitch_rad, double roll_rad, double gyro_x,
                   double gyro_y) {
  BalanceInput in;
  in.dt_s = 0.01;
  in.mode = mode;
  in.support = support;
  in.torso_pitch_rad = pitch_rad;
  in.torso_roll_rad = roll_rad;
  in.gyro_rad_s = {gyro_x, gyro_y, 0.0};
  in.fsr_kg = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  in.phase = 0.4;
  return in;
}

TEST(BalanceControllers, NamesListTheIssue13Controllers) {
  const std::vector<std::string> names = balance_controller_names();
  for (const char* n : {"none", "torso_p", "unsw", "mrl", "ours"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_EQ(make_balance_controller(n)->name(), n);
  }
}

TEST(BalanceControllers, UnswFiltersGyroAndPutsAFifthOfItOnTheSupportAnkle) {
  UnswGyroController c;  // alpha 0.8, divisor 25
  const BalanceAdjustment a = c.update(input(MotionMode::kWalk, SupportFoot::kLeft, 0.3, 0.2, 0.25, 0.5));
  EXPECT_DOUBLE_EQ(a.left_ankle_pitch_rad, 0.2 * 0.5 / 25.0);  // f = 0.1
  EXPECT_EQ(a.right_ankle_pitch_rad, 0.0);
  EXPECT_EQ(a.left_ankle_roll_rad, 0.0);  // no coronal feedback while walking
  const BalanceAdjustment b = c.update(input(MotionMode::kWalk, SupportFoot::kLeft, 0.0, 0.0, 0.25, 0.5));
  EXPECT_DOUBLE_EQ(b.left_ankle_pitch_rad, (0.8 * 0.1 + 0.2 * 0.5) / 25.0);  // f = 0.18
  // Standing: both ankles. Kick on the right support foot: pitch and roll on the right ankle only.
  c.reset();
  const BalanceAdjustment s = c.update(input(MotionMode::kStand, SupportFoot::kBoth, 0, 0, 0.25, 0.5));
  EXPECT_DOUBLE_EQ(s.left_ankle_pitch_rad, 0.004);
  EXPECT_DOUBLE_EQ(s.right_ankle_pitch_rad, 0.004);
  c.reset();
  const BalanceAdjustment k = c.update(input(MotionMode::kKick, SupportFoot::kRight, 0, 0, 0.25, 0.5));
  EXPECT_DOUBLE_EQ(k.right_ankle_pitch_rad, 0.004);
  EXPECT_DOUBLE_EQ(k.right_ankle_roll_rad, 0.2 * 0.25 / 25.0);
  EXPECT_EQ(k.left_ankle_pitch_rad, 0.0);
  EXPECT_EQ(k.left_ankle_roll_rad, 0.0);
}

MrlPidParameters mrl_gains() {
  MrlPidParameters p;
  p.yp = -0.5;
  p.yi = -0.2;
  p.yd = -0.04;
  p.xp = -0.4;
  p.xi = -0.1;
  p.xd = -0.03;
  p.min_theta_y_rad = -0.1;
  p.max_theta_y_rad = 0.1;
  p.history_length = 3;
  return p;
}

TEST(BalanceControllers, MrlPidMatchesTheExcerptWithDeadBandAndCroppedHistory) {
  MrlPidController c(mrl_gains());
  // 1: e = -0.05 inside the dead band: P = -0.5 (-0.05 + 0.93 * 0.05) = 0.00175; history [-0.05]:
  //    I = -0.2 * -0.05 * 0.01 = 0.0001; D = -0.04 * -0.3 = 0.012.
  BalanceAdjustment a = c.update(input(MotionMode::kWalk, SupportFoot::kRight, 0.05, 0, 0, 0.3));
  EXPECT_NEAR(a.right_ankle_pitch_rad, 0.00175 + 0.0001 + 0.012, 1e-12);
  EXPECT_EQ(a.left_ankle_pitch_rad, 0.0);
  // 2: e = -0.2 outside: P = -0.5 (-0.2 + 0.93 * 0.09) = 0.05815; history entry cropped to -0.1:
  //    [-0.1, -0.05], I = -0.2 * -0.15 * 0.01 = 0.0003; D = 0.
  a = c.update(input(MotionMode::kWalk, SupportFoot::kRight, 0.2, 0, 0, 0.0));
  EXPECT_NEAR(a.right_ankle_pitch_rad, 0.05815 + 0.0003, 1e-12);
  // 3, 4: e = 0; the history keeps 3 entries: [0, -0.1, -0.05] then [0, 0, -0.1].
  a = c.update(input(MotionMode::kWalk, SupportFoot::kRight, 0.0, 0, 0, 0.0));
  EXPECT_NEAR(a.right_ankle_pitch_rad, 0.0003, 1e-12);
  a = c.update(input(MotionMode::kWalk, SupportFoot::kRight, 0.0, 0, 0, 0.0));
  EXPECT_NEAR(a.right_ankle_pitch_rad, 0.0002, 1e-12);
  EXPECT_EQ(a.right_ankle_roll_rad, 0.0);  // coronal output only during a kick
}

TEST(BalanceControllers, MrlCoronalTermGoesToTheSupportAnkleRollDuringAKick) {
  MrlPidController c(mrl_gains());
  // e_x = -0.1: P = -0.4 (-0.1 + 0.6 * 0.09) = 0.0184; history [-0.1] (not cropped): I = -0.1 * -0.1 *
  // 0.01 = 0.0001; edot = -0.2, crop(edot, -0, 0) = 0: D = -0.03 * -0.2 = 0.006.
  const BalanceAdjustment a = c.update(input(MotionMode::kKick, SupportFoot::kLeft, 0.0, 0.1, 0.2, 0.0));
  EXPECT_NEAR(a.left_ankle_roll_rad, 0.0184 + 0.0001 + 0.006, 1e-12);
  EXPECT_EQ(a.right_ankle_roll_rad, 0.0);
}

TEST(BalanceControllers, OursIsCapturePointFeedbackWithStepAdjustment) {
  CapturePointParameters p;
  p.gyro_alpha = 0.0;
  p.ankle_pitch_gain = 0.3;
  p.ankle_pitch_rate_gain = 0.02;
  p.ankle_roll_gain = 0.2;
  p.ankle_roll_rate_gain = 0.0;
  p.hip_pitch_gain = 0.1;
  p.hip_roll_gain = 0.0;
  p.step_gain = 1.0;
  p.step_dead_band_rad = 0.02;
  p.max_step_forward_m = 0.06;
  p.max_offset_rad = 0.2;
  p.bias_time_constant_s = 0.0;
  CapturePointController c(p);
  const double omega = std::sqrt(9.81 / 0.26);
  const double xi = 0.05 + 0.3 / omega;  // pitch 0.05 rad, gyro y 0.3 rad/s
  const BalanceAdjustment a = c.update(input(MotionMode::kWalk, SupportFoot::kLeft, 0.05, 0.0, 0.0, 0.3));
  EXPECT_NEAR(a.left_ankle_pitch_rad, 0.3 * xi + 0.02 * 0.3, 1e-12);
  EXPECT_NEAR(a.left_hip_pitch_rad, 0.1 * xi, 1e-12);
  EXPECT_NEAR(a.step_forward_m, 0.26 * (xi - 0.02), 1e-12);
  EXPECT_EQ(a.right_ankle_pitch_rad, 0.0);
  // Later in the same step (phase >= 0.5) the step decision is held even when xi is back to 0.
  BalanceInput late = input(MotionMode::kWalk, SupportFoot::kLeft, 0.0, 0.0, 0.0, 0.0);
  late.phase = 0.7;
  EXPECT_NEAR(c.update(late).step_forward_m, 0.26 * (xi - 0.02), 1e-12);
  // The next step starts without one.
  late.phase = 0.1;
  EXPECT_EQ(c.update(late).step_forward_m, 0.0);
}

TEST(BalanceControllers, OursMovesTheAnkleFeedbackToTheFootThatCarriesTheLoad) {
  CapturePointParameters p;
  p.gyro_alpha = 0.0;
  CapturePointController c(p);
  BalanceInput in = input(MotionMode::kWalk, SupportFoot::kLeft, 0.05, 0.0, 0.0, 0.0);
  in.fsr_kg = {0, 0, 0, 0, 1.0, 1.0, 0.5, 0.5};  // the engine says left, the FSRs say right
  const BalanceAdjustment a = c.update(in);
  EXPECT_NEAR(a.right_ankle_pitch_rad, p.ankle_pitch_gain * 0.05, 1e-12);
  EXPECT_EQ(a.left_ankle_pitch_rad, 0.0);
}

}  // namespace
}  // namespace naoloop::stability
