// The ZMP preview-control walking engine ("preview"): Kajita et al. 2003's cart-table walk, run cycle
// by cycle behind the walking-engine interface (motion/walk/walking_engine.h), with the leg IK of
// common/motion/walk and a balance controller plugged in by name.
//
// FRAMES
//   ground  the walk's ground frame (zmp_reference.h): origin on the floor midway between the sole
//           origins at the engine's start, x forward, y left, z up; yaw counter-clockwise. The footsteps,
//           the ZMP and the CoM live in it. The odometry (walking_engine.h) is the hip centre's pose in
//           it minus the pose at the start.
//   body    the level hip frame H of walk_engine.h: origin at the hip centre (midway between the
//           HipYawPitch joints), z up against gravity, x forward; its yaw psi is the mean of the two
//           soles' yaws. The torso is pitched by torso_pitch_rad (theta) in it: R_H_torso = Ry(theta),
//           p_torso = c + Ry(theta)^T p_H, c the hip centre in the torso (from the URDF).
//   sole    each sole's frame of the URDF (kinematics/nao_model.h), flat on the floor when down.
//
// EACH CYCLE k (t = k dt, dt the sensors' cycle; the gains are solved again if it changes)
//   1. Steps (step_queue.h): at a support change the plan after the next landing is re-made from the
//      request (forward v_x, left v_y, turn w_z, clamped to the max speeds): each step moves the stance
//      by (v_x T, 2 v_y T or 0, 2 w_z T or 0) (the leading foot carries the sideways and turning share),
//      limited to the ellipsoid (v_x,max T, 2 v_y,max T, 2 w_z,max T) and by a forward change of at
//      most forward_accel T^2 per step. A stand request plans the stop on both feet.
//   2. ZMP reference p_ref(t) (zmp_reference.h): on the support sole's ZMP target (its origin moved
//      zmp_forward_m along the sole's x and zmp_inward_m towards the other foot), crossing to the next
//      within the last double_support_s of each support of length T = step_s.
//   3. Preview control, one axis at a time (preview_controller.h): x(k) = [c, c', c''] of the
//      cart-table with z_c = com_height_m,
//        u(k) = -G_I sum e - G_x x(k) - sum_{j=1..N} G_d(j) p_ref(t + j dt),  x(k+1) = A x(k) + B u(k),
//      N = preview_s / dt. The commanded CoM is c(k+1) (the targets are where the robot is to be at
//      the next cycle). Gains from the Riccati solution, once per cycle length: Qe = zmp_error_weight,
//      R = jerk_weight (defaults Kajita's 1 and 1e-6; the preview 1.2 s: preview_controller.h says why).
//   4. Feet at t + dt (step_queue.h, swing_trajectory.h): the support sole flat at its place, the swing
//      sole on the quintic from lift-off to touchdown, lifted step_height_m at mid-swing.
//   5. Body: psi = mean(yaw_left, yaw_right); the hip centre h = c - R(psi) (com_forward_m, 0) at
//      height hip_height_m: the CoM is taken as a point fixed in the level body frame, com_forward_m
//      ahead of the hip centre (the mass model's trim; config).
//   6. Soles in H: p_H = R(psi)^T (p_ground - h), yaw_H = yaw - psi; in the torso by the pitch above;
//      leg IK (leg_ik.h) from the previous cycle's answer.
//   7. Balance controller (mode walk while walking, else stand; support = the foot carrying the robot,
//      both in double support; phase of the support): its offsets added, then the joint limits.
//   Observer (walk_observer.h, before 3.): the readings of this cycle correct x(k) per axis: the
//      kinematic CoM (the CoM point of 5. carried through the measured legs from the planned support
//      sole, flat on the floor; the mean of both soles in double support) and the measured ZMP below
//      (none in the air), delay_cycles late, moved forward with the jerks applied since. The
//      controllers take `observer.feedback` of the difference (0: they run on their own model).
//   Step adjustment (capture_step.h), in single support when max_step_shift_m > 0, once per support:
//      when the observed capture point's deviation from the plan's, xi = c + c'/w, put on the ZMP
//      reference leaves the support sole by more than capture_margin_m, the next landing moves by the
//      deviation predicted at touchdown, at most max_step_shift_m.
//   Measured ZMP (WalkOutput::zmp): the FSRs' centre of pressure through the planned sole poses (the
//      left FSR positions of the config, mirrored in y for the right foot).
//
// HEADING HOLD: while walking without a turn request, the gyro's yaw rate integrated is compared with
//   the heading the walk had when it last stopped turning; the steps' turn gets -heading_gain_per_s
//   times the difference (at most max_heading_correction_rad_s), so steps slipping in yaw on the floor
//   are turned back from the next support change on. Not while standing or asked to turn. Anti-windup:
//   once the plan's heading is 0.3 rad off the held one (the robot not following), it turns no further.
// STAND-UP: the first step() moves every joint from the measured pose to the stand pose along
//   q0 + (q_s - q0) (1 - cos(pi t / stand_up_s)) / 2, the balance controller not called (reset at the end).
// STAND: the CoM at rest above the middle of the feet's ZMP targets. A kick request is a stand request
//   (this engine does not kick).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "motion/preview_walk/preview_controller.h"
#include "motion/preview_walk/preview_walk_parameters.h"
#include "motion/preview_walk/step_queue.h"
#include "motion/preview_walk/walk_observer.h"
#include "motion/walk/joint_targets.h"
#include "motion/walk/leg_ik.h"
#include "motion/walk/walking_engine.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::preview_walk {

class PreviewWalkEngine final : public walk::WalkingEngine {
 public:
  // `model` must outlive the engine. Throws std::runtime_error when the stand pose is out of reach.
  PreviewWalkEngine(const kinematics::NaoModel& model, PreviewWalkParameters parameters);

  std::string name() const override { return "preview"; }
  void request(const walk::WalkRequest& request) override;
  walk::WalkOutput step(const walk::WalkSensors& sensors, stability::BalanceController* balance) override;
  const std::array<double, robot::kNumJoints>& stand_pose_rad() const override { return stand_pose_; }
  walk::OdometryScale odometry_scale() const override { return parameters_.odometry_scale; }

  const PreviewWalkParameters& parameters() const { return parameters_; }
  // T_torso_sole of a sole at a ground pose, the hip centre at `hip` (ground, m) with yaw `psi_rad`.
  kinematics::Transformd sole_in_torso(const FootPose& sole, const Eigen::Vector2d& hip,
                                       double psi_rad) const;

 private:
  enum class Stage { kStandUp, kStand, kWalk };

  WalkCommand command() const;  // the request clamped to the max speeds (zero unless walking)
  void ensure_gains(double dt_s);
  bool stand_up(double dt_s, walk::WalkOutput& out);
  void advance_stage(double now_s);
  Eigen::Vector2d track_zmp(double now_s, double dt_s);  // returns the jerks applied
  FeetNow feet(double t_s) const;
  Eigen::Vector2d kinematic_com_m(const walk::WalkSensors& sensors, const FeetNow& feet) const;
  std::optional<Eigen::Vector2d> measured_zmp_m(const walk::WalkSensors& sensors, const FeetNow& feet) const;
  void observe(const walk::WalkSensors& sensors, double now_s);
  void adjust_step(double now_s);
  void write_state(const FeetNow& feet, const Eigen::Vector2d& hip, double psi, double now_s,
                   const walk::WalkSensors& sensors, walk::WalkOutput& out) const;
  void solve_legs(const FeetNow& feet, const Eigen::Vector2d& hip, double psi, walk::WalkOutput& out);

  PreviewWalkParameters parameters_;
  walk::LegIk ik_;
  Eigen::Vector3d hip_centre_in_torso_;
  double hip_half_width_m_ = 0.05;
  StepQueue queue_;
  std::array<double, robot::kNumJoints> stand_pose_{};
  walk::JointLimitTable joint_limits_;  // the URDF's
  walk::LegAngles last_legs_;

  walk::WalkRequest request_;
  Stage stage_ = Stage::kStandUp;
  bool started_ = false;
  std::array<double, robot::kNumJoints> stand_up_from_{};
  double stand_up_time_s_ = 0.0;
  long long cycle_ = 0;  // engine clock: t = cycle_ dt
  double dt_s_ = 0.0;    // the cycle the gains were solved for
  StancePose stance_;    // the feet's stance while standing
  std::unique_ptr<PreviewController> x_, y_;
  std::unique_ptr<WalkObserver> observer_;
  Eigen::Vector2d kinematic_com_m_ = Eigen::Vector2d::Zero();  // this cycle's reading
  bool observing_ = false;             // the observer runs (from the first cycle after the stand-up)
  std::vector<double> ref_x_, ref_y_;  // p_ref(t .. t + N dt)
  Eigen::Vector2d zmp_reference_now_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d hip_at_start_ = Eigen::Vector2d::Zero();
  bool adjusted_this_support_ = false;
  std::uint64_t step_count_ = 0;
  std::uint64_t capture_steps_ = 0;  // landings moved by adjust_step()
  double measured_yaw_rad_ = 0.0;    // the gyro's yaw rate integrated
  double held_yaw_rad_ = 0.0;        // the heading a straight walk holds
  double planned_yaw_rad_ = 0.0;     // the plan's heading, moved with the plan from held_yaw_rad_ on
  double last_psi_rad_ = 0.0;        // the plan's body yaw, last cycle
  double heading_error_rad_ = 0.0;
};

}  // namespace naoloop::preview_walk
