// The walking engine's parameters (config/motion/walk.yaml), with units. See walk_engine.h for the
// equations each one enters.
#pragma once

#include <string>

#include "motion/walk/odometry_scale.h"

namespace naoloop::walk {

struct KickParameters {
  double shift_s = 0.8;         // move the torso over the support foot
  double lift_s = 0.4;          // raise the kicking foot (and draw it back)
  double swing_s = 0.15;        // swing it forward
  double return_s = 0.4;        // bring it back under the hip
  double lower_s = 0.4;         // put it down
  double unshift_s = 0.8;       // move the torso back between the feet
  double shift_m = 0.07;        // lateral torso shift towards the support foot
  double lift_height_m = 0.04;  // kicking sole above the floor
  double back_m = 0.03;         // drawn back during the lift
  double forward_m = 0.08;      // ahead of the hip at the end of the swing
  double total_s() const { return shift_s + lift_s + swing_s + return_s + lower_s + unshift_s; }
};

struct WalkParameters {
  // Geometry
  double period_s = 0.25;        // one step (single support), T
  double hip_height_m = 0.23;    // hip joints above the floor (walking and standing)
  double step_height_m = 0.02;   // swing sole's peak lift, H
  double foot_forward_m = 0.0;   // soles ahead of the hip joints in the stand (CoM trim)
  double foot_spread_m = 0.0;    // soles further out than the hip joints (each side)
  double torso_pitch_rad = 0.0;  // torso lean the gait holds (the balance reference)
  double hip_sway_m = 0.0;       // peak lateral torso sway towards the support foot, A
  // Speeds and their limits (the request is clamped to these)
  double max_forward_mps = 0.3;
  double max_backward_mps = 0.15;
  double max_left_mps = 0.1;
  double max_turn_rad_s = 0.8;
  double forward_accel_mps2 = 0.4;  // change of speed per step at most accel * T
  double left_accel_mps2 = 0.4;
  double turn_accel_rad_s2 = 2.0;
  // Support switching from foot pressure
  double switch_min_phase = 0.5;      // the swing foot may take over only after this phase
  double switch_timeout_phase = 1.3;  // the step ends here whatever the feet say
  double fsr_min_total_kg = 1.0;      // below this total (no contact data) steps end at phase 1
  // Stand-up and stiffness
  double stand_up_s = 1.0;  // interpolation from the first measured pose to the stand
  double leg_stiffness = 1.0;
  double arm_stiffness = 0.4;
  double head_stiffness = 0.4;
  double arm_swing_rad_per_m = 0.0;  // shoulder pitch swing against the opposite foot's x
  KickParameters kick;
  OdometryScale odometry_scale;  // what its steps make over the floor (odometry_scale.h)
};

// Reads walk.yaml (empty path: config/motion/walk.yaml). Every key is optional (defaults above) but
// known; bad values (out of range, period not positive, a kick phase not positive, ...) and unknown keys
// throw util::InputError naming the file and the field.
WalkParameters load_walk_parameters(const std::string& path = "");

}  // namespace naoloop::walk
