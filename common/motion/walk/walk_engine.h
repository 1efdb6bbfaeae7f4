// The walking engine: an open-loop gait after rUNSWift's Walk2014 (the UNSW walk), with a balance
// controller plugged in (common/motion/stability). No DDS, no physics: joint angles in, joint targets out.
//
// FRAMES
//   torso  the body frame: x forward, y left, z up (kinematics/nao_model.h).
//   H      the level hip frame: origin at the hip centre (midway between the two HipYawPitch joints,
//          (0, 0, -0.085) m in the torso), z up against gravity, x forward in the horizontal plane.
//          The gait holds the torso pitched forward by torso_pitch_rad (theta) relative to H:
//          R_H_torso = Ry(theta), so p_torso = c + Ry(theta)^T p_H with c the hip centre in the torso.
//   Foot places are offsets (x, y, yaw) of each sole from its stand place in H. The stand place of a
//   sole is (foot_forward_m, +-(w + foot_spread_m), -hip_height_m), w the hip
//          joint's lateral offset (0.05 m), flat, pointing forward.
//
// STEP (one single-support phase of duration T = period_s; phase s = t / T)
//   At each step boundary the speeds v = (forward, left, turn) move towards the request by at most
//   accel * T each (acceleration limits), clamped to the max speeds; the swing foot becomes the support
//   foot; the step starts where the feet are and ends at (swing w, support u, side(w) = +1 left):
//     forward  x_w(end) = +v_x T / 2,  x_u(end) = -v_x T / 2    (torso moves v_x T per step)
//     sideways d = v_y T:  if d * side(w) > 0 (the foot on the side of motion swings, "opening"):
//              y_w(end) = d, y_u(end) = -d;  else ("closing") y_w(end) = y_u(end) = 0
//     turning  a = w_z T: the same opening/closing rule on yaw; yaw_left = -yaw_right at every instant
//              (one HipYawPitch motor: the IK meets the relative yaw, leg_ik.h). Torso moves v_y T and turns
//              w_z T per step.
//   Within the step:
//     support  p_u(s) = p_u(0) + (p_u(end) - p_u(0)) s                (linear: constant torso speed)
//     swing    p_w(s) = p_w(0) + (p_w(end) - p_w(0)) (1 - cos(pi s)) / 2
//     yaw      both feet (1 - cos(pi s)) / 2
//     lift     z_w(s) = H (1 - cos(2 pi s)) / 2                        (H = step_height_m, peak at s = 1/2)
//     sway     the torso moves towards the support foot by A sin(pi s) (A = hip_sway_m): both soles' y
//              in H shift by -+A sin(pi s). Over two steps this is one sine of period 2T.
//   Support switch (foot pressure, as Walk2014): with L_w, L_u the total FSR load of the swing and
//   support foot, the step ends when s >= switch_min_phase and L_w > L_u, or s >= switch_timeout_phase;
//   when the FSR total is below fsr_min_total_kg (no contact data) it ends at s = 1. Past s = 1 the
//   feet hold their end places on the floor. The next step starts from the feet at the switch (its
//   phase 0 is the old step's phase at the switch); a swing foot that landed early at lift z0 goes
//   down as z0 max(0, 1 - 2 s) in the new step.
//   Walking in place is kWalk at zero speed. A stand request brings the speeds to 0 and stops at the
//   first step boundary where both feet are back at their stand places.
//
// KICK (kick_motion.h): from the stand, on the chosen foot, standing on the other.
// STAND-UP: the first step() call records the measured joints q0 and moves every joint to the stand
//   pose q_s along q0 + (q_s - q0) (1 - cos(pi t / stand_up_s)) / 2; the balance controller is not
//   called during it (and is reset at its end).
// BALANCE: each cycle after the stand-up the controller gets the mode, support foot, phase, the
//   measured torso angles and the reference (roll 0, pitch theta); its ankle and hip offsets are added
//   to the IK joint angles, its step adjustment to the swing foot's landing place. The targets are
//   then clamped to the joint limits (clamped_joints counts how many were).
// LEG IK (leg_ik.h): the sole poses in the torso frame -> 11 leg joints (HipYawPitch shared).
// ODOMETRY: the current speeds (after the acceleration limits) integrated over the walking cycles, in
//   the odometry frame of walking_engine.h (open loop: what the gait commands, not what the feet did).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "motion/stability/balance_controller.h"
#include "motion/walk/gait_step.h"
#include "motion/walk/leg_ik.h"
#include "motion/walk/walk_parameters.h"
#include "motion/walk/walking_engine.h"
#include "platform/kinematics/nao_model.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::walk {

class WalkEngine final : public WalkingEngine {
 public:
  // `model` must outlive the engine (it is kept by reference). Throws std::runtime_error when the stand
  // pose is out of the legs' reach.
  WalkEngine(const kinematics::NaoModel& model, WalkParameters parameters);
  std::string name() const override { return "walk2014"; }
  void request(const WalkRequest& request) override;  // takes effect at the next step boundary
  // One cycle: stands up from whatever pose the joints are in (first call), then follows the request.
  WalkOutput step(const WalkSensors& sensors,
                  stability::BalanceController* balance /* may be null */) override;

  const WalkParameters& parameters() const { return parameters_; }
  // The stand pose the engine stands in (wire order).
  const std::array<double, robot::kNumJoints>& stand_pose_rad() const override { return stand_pose_; }
  OdometryScale odometry_scale() const override { return parameters_.odometry_scale; }
  // T_torso_sole of a sole at a place (offset from its stand place), lifted and with the torso shifted
  // left by sway_left_m: the geometry of the file comment.
  kinematics::Transformd sole_in_torso(bool left, const FootPlace& place, double lift_m,
                                       double sway_left_m) const;

 private:
  enum class Stage { kStandUp, kStand, kWalk, kKick };

  // What the stage gives this cycle: the phase, the support foot and the mode the balance controller
  // sees, and the kicking foot.
  struct StageCycle {
    double phase = 0;
    stability::SupportFoot support = stability::SupportFoot::kBoth;
    stability::MotionMode mode = stability::MotionMode::kStand;
    bool kick_left = true;
  };

  // The phases of step(), in order (no allocation in any of them).
  StageCycle advance_stage(const WalkSensors& sensors, stability::BalanceController* balance,
                           WalkOutput& out);
  void advance_walk(double dt, const WalkSensors& sensors, StageCycle& cycle);
  FeetAtPhase place_feet(double phase, bool kick_left, const stability::BalanceAdjustment& balance);

  void start_walk();
  void start_kick();
  void integrate_odometry(double dt);
  void end_step();
  std::array<double, robot::kNumJoints> joints_for(const FeetPlaces& feet, double left_lift_m,
                                                   double right_lift_m, double sway_left_m, WalkOutput& out);

  const kinematics::NaoModel& model_;
  WalkParameters parameters_;
  LegIk ik_;
  Eigen::Vector3d hip_centre_in_torso_;
  double hip_half_width_m_ = 0.05;  // hip joint from the hip centre (URDF: 0.05)
  std::array<double, robot::kNumJoints> stand_pose_{};
  LegAngles last_legs_;

  WalkRequest request_;
  bool kick_pending_ = false;
  Stage stage_ = Stage::kStandUp;
  bool started_ = false;
  std::array<double, robot::kNumJoints> stand_up_from_{};
  double stage_time_s_ = 0;  // time in the stand-up, the kick or the current step
  StepPlan plan_;
  StepPlan applied_plan_;        // plan_ with the balance controller's step adjustment, last cycle
  double lift_at_switch_m_ = 0;  // lift of the new support foot when its step ended early
  FeetPlaces feet_;              // where the feet are (set each walking cycle)
  Speeds speeds_;
  std::uint64_t step_count_ = 0;
  bool kick_left_ = true;
  WalkOdometry odometry_;  // the commanded speeds integrated over the walking cycles
};

}  // namespace naoloop::walk
