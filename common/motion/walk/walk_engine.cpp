#include "motion/walk/walk_engine.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motion/walk/joint_targets.h"
#include "motion/walk/kick_motion.h"

namespace naoloop::walk {
namespace {

using robot::index;
using robot::Joint;
using stability::MotionMode;
using stability::SupportFoot;

double left_load_kg(const std::array<double, 8>& fsr) { return fsr[0] + fsr[1] + fsr[2] + fsr[3]; }
double right_load_kg(const std::array<double, 8>& fsr) { return fsr[4] + fsr[5] + fsr[6] + fsr[7]; }

}  // namespace

WalkEngine::WalkEngine(const kinematics::NaoModel& model, WalkParameters parameters)
    : model_(model), parameters_(parameters), ik_(model) {
  const auto& robot = model.robot();
  hip_centre_in_torso_ = 0.5 * (robot.joint(kinematics::kLeftLegJointNames[0]).origin.translation +
                                robot.joint(kinematics::kRightLegJointNames[0]).origin.translation);
  hip_half_width_m_ = 0.5 * (robot.joint(kinematics::kLeftLegJointNames[0]).origin.translation.y() -
                             robot.joint(kinematics::kRightLegJointNames[0]).origin.translation.y());
  const FeetPlaces stand{};
  const LegIkResult legs =
      ik_.solve(sole_in_torso(true, stand.left, 0, 0), sole_in_torso(false, stand.right, 0, 0), nullptr);
  if (!legs.converged) {
    throw std::runtime_error("walk: the stand pose (hip height " + std::to_string(parameters_.hip_height_m) +
                             " m) is out of the legs' reach");
  }
  last_legs_ = legs.angles;
  stand_pose_ = robot::standing_pose_rad();
  write_legs(legs.angles, stand_pose_);
}

void WalkEngine::request(const WalkRequest& request) {
  request_ = request;
  if (request.mode == MotionMode::kKick) kick_pending_ = true;
}

kinematics::Transformd WalkEngine::sole_in_torso(bool left, const FootPlace& place, double lift_m,
                                                 double sway_left_m) const {
  const double side = left ? 1.0 : -1.0;
  const Eigen::Vector3d in_h(parameters_.foot_forward_m + place.x_m,
                             side * (hip_half_width_m_ + parameters_.foot_spread_m) + place.y_m - sway_left_m,
                             -parameters_.hip_height_m + lift_m);
  const Eigen::Matrix3d torso_in_h = Eigen::AngleAxisd(parameters_.torso_pitch_rad, Eigen::Vector3d::UnitY())
                                         .toRotationMatrix();  // R_H_torso
  kinematics::Transformd out;
  out.rotation =
      torso_in_h.transpose() * Eigen::AngleAxisd(place.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation = hip_centre_in_torso_ + torso_in_h.transpose() * in_h;
  return out;
}

std::array<double, robot::kNumJoints> WalkEngine::joints_for(const FeetPlaces& feet, double left_lift_m,
                                                             double right_lift_m, double sway_left_m,
                                                             WalkOutput& out) {
  const LegIkResult legs =
      ik_.solve(sole_in_torso(true, feet.left, left_lift_m, sway_left_m),
                sole_in_torso(false, feet.right, right_lift_m, sway_left_m), &last_legs_);
  if (legs.converged) last_legs_ = legs.angles;
  out.ik_residual = legs.max_residual;
  std::array<double, robot::kNumJoints> q = stand_pose_;
  write_legs(last_legs_, q);
  const double swing = parameters_.arm_swing_rad_per_m;
  q[index(Joint::kLShoulderPitch)] -= swing * feet.right.x_m;
  q[index(Joint::kRShoulderPitch)] -= swing * feet.left.x_m;
  return q;
}

void WalkEngine::start_walk() {
  const Speeds target =
      clamp_speeds({request_.forward_mps, request_.left_mps, request_.turn_rad_s}, parameters_);
  speeds_ = accelerate(Speeds{}, target, parameters_);
  // The foot on the side of a sideways or turning motion swings first (an opening step).
  const bool swing_right = speeds_.left_mps < 0 || (speeds_.left_mps == 0 && speeds_.turn_rad_s < 0);
  plan_ =
      plan_step(FeetPlaces{}, swing_right ? SupportFoot::kLeft : SupportFoot::kRight, speeds_, parameters_);
  feet_ = FeetPlaces{};
  applied_plan_ = plan_;
  lift_at_switch_m_ = 0;
  stage_ = Stage::kWalk;
  stage_time_s_ = 0;
}

void WalkEngine::end_step() {
  ++step_count_;
  const bool walking = request_.mode == MotionMode::kWalk;
  const Speeds target =
      walking ? clamp_speeds({request_.forward_mps, request_.left_mps, request_.turn_rad_s}, parameters_)
              : Speeds{};
  speeds_ = accelerate(speeds_, target, parameters_);
  const auto at_stand = [](const FootPlace& f) {
    return std::abs(f.x_m) < 1e-9 && std::abs(f.y_m) < 1e-9 && std::abs(f.yaw_rad) < 1e-9;
  };
  const bool still = speeds_.forward_mps == 0 && speeds_.left_mps == 0 && speeds_.turn_rad_s == 0;
  if (!walking && still && at_stand(feet_.left) && at_stand(feet_.right)) {
    stage_ = Stage::kStand;
    stage_time_s_ = 0;
    return;
  }
  const SupportFoot next = plan_.support == SupportFoot::kLeft ? SupportFoot::kRight : SupportFoot::kLeft;
  plan_ = plan_step(feet_, next, speeds_, parameters_);
  stage_time_s_ = 0;
}

// The commanded speeds integrated: where the open-loop gait thinks the torso went.
void WalkEngine::integrate_odometry(double dt) {
  if (stage_ != Stage::kWalk) return;
  const double c = std::cos(odometry_.theta_rad), s = std::sin(odometry_.theta_rad);
  odometry_.x_m += (c * speeds_.forward_mps - s * speeds_.left_mps) * dt;
  odometry_.y_m += (s * speeds_.forward_mps + c * speeds_.left_mps) * dt;
  odometry_.theta_rad = std::remainder(odometry_.theta_rad + speeds_.turn_rad_s * dt, 2 * M_PI);
}

void WalkEngine::start_kick() {
  kick_pending_ = false;
  kick_left_ = request_.kick_foot == WalkRequest::KickFoot::kLeft;
  stage_ = Stage::kKick;
  stage_time_s_ = 0;
}

// 1. Advances the stage's clock and takes the transitions it allows (the stand-up writes its targets).
WalkEngine::StageCycle WalkEngine::advance_stage(const WalkSensors& sensors,
                                                 stability::BalanceController* balance, WalkOutput& out) {
  const double dt = sensors.dt_s;
  StageCycle cycle;
  cycle.kick_left = kick_left_;
  if (stage_ == Stage::kStandUp) {
    stage_time_s_ += dt;
    if (stage_time_s_ >= parameters_.stand_up_s) {
      stage_ = Stage::kStand;
      if (balance != nullptr) balance->reset();
    } else {
      const double s = smooth_step(parameters_.stand_up_s > 0 ? stage_time_s_ / parameters_.stand_up_s : 1.0);
      for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
        out.position_rad[j] = stand_up_from_[j] + (stand_pose_[j] - stand_up_from_[j]) * s;
      }
      out.standing_up = true;
      cycle.phase = s;
    }
  }
  if (stage_ == Stage::kStand) {
    if (kick_pending_) {
      start_kick();
    } else if (request_.mode == MotionMode::kWalk) {
      start_walk();
    }
  }
  if (stage_ == Stage::kWalk) {
    advance_walk(dt, sensors, cycle);
    integrate_odometry(dt);
  }
  if (stage_ == Stage::kKick) {
    stage_time_s_ += dt;
    cycle.kick_left = kick_left_;
    if (stage_time_s_ >= parameters_.kick.total_s()) {
      stage_ = Stage::kStand;
      stage_time_s_ = 0;
    } else {
      cycle.mode = MotionMode::kKick;
      cycle.support = cycle.kick_left ? SupportFoot::kRight : SupportFoot::kLeft;
      cycle.phase = stage_time_s_ / parameters_.kick.total_s();
    }
  }
  return cycle;
}

// The walk's clock: the support switch from foot pressure, then the phase of the step.
void WalkEngine::advance_walk(double dt, const WalkSensors& sensors, StageCycle& cycle) {
  stage_time_s_ += dt;
  double s = stage_time_s_ / parameters_.period_s;
  const double left_kg = left_load_kg(sensors.fsr_kg), right_kg = right_load_kg(sensors.fsr_kg);
  const bool swing_left = plan_.support == SupportFoot::kRight;
  const double swing_kg = swing_left ? left_kg : right_kg, support_kg = swing_left ? right_kg : left_kg;
  const bool contact_data = left_kg + right_kg >= parameters_.fsr_min_total_kg;
  const bool switch_now = contact_data ? (s >= parameters_.switch_min_phase && swing_kg > support_kg) ||
                                             s >= parameters_.switch_timeout_phase
                                       : s >= 1.0 - 1e-9;
  if (switch_now) {
    // The next step starts where the feet are now (the end places when the step ran its course).
    const FeetAtPhase now = feet_at_phase(applied_plan_, std::min(s, 1.0), parameters_);
    feet_ = now.places;
    lift_at_switch_m_ = swing_left ? now.left_lift_m : now.right_lift_m;
    end_step();
    if (stage_ == Stage::kWalk) stage_time_s_ = 0;
    s = 0;
    if (stage_ == Stage::kStand && kick_pending_) start_kick();
  }
  if (stage_ == Stage::kWalk) {
    cycle.phase = std::min(s, 1.0);
    cycle.support = plan_.support;
    cycle.mode = MotionMode::kWalk;
  }
}

// 3. Where the feet are this cycle (the balance controller may move the swing foot's landing place).
FeetAtPhase WalkEngine::place_feet(double phase, bool kick_left,
                                   const stability::BalanceAdjustment& balance) {
  FeetAtPhase feet{};
  if (stage_ == Stage::kWalk) {
    StepPlan plan = plan_;
    FootPlace& landing = plan.support == SupportFoot::kRight ? plan.end.left : plan.end.right;
    landing.x_m += balance.step_forward_m;
    landing.y_m += balance.step_left_m;
    applied_plan_ = plan;
    feet = feet_at_phase(plan, phase, parameters_);
    // A foot that landed early (before phase 1) goes down over the first half of the next step.
    (plan.support == SupportFoot::kLeft ? feet.left_lift_m : feet.right_lift_m) +=
        lift_at_switch_m_ * std::max(0.0, 1.0 - 2.0 * phase);
    feet_ = feet.places;
  } else if (stage_ == Stage::kKick) {
    const KickPose kick = kick_pose(parameters_.kick, stage_time_s_, kick_left);
    (kick_left ? feet.places.left : feet.places.right) = kick.kicking;
    (kick_left ? feet.left_lift_m : feet.right_lift_m) = kick.kicking_lift_m;
    feet.sway_left_m = kick.torso_left_m;
    feet_ = FeetPlaces{};
  } else {
    feet_ = FeetPlaces{};
  }
  return feet;
}

WalkOutput WalkEngine::step(const WalkSensors& sensors, stability::BalanceController* balance) {
  WalkOutput out;
  if (!started_) {
    started_ = true;
    stand_up_from_ = sensors.joint_position_rad;
    stage_ = Stage::kStandUp;
    stage_time_s_ = 0;
  }

  // 1. Advance the stage's clock and take the transitions it allows.
  const StageCycle cycle = advance_stage(sensors, balance, out);
  out.mode = cycle.mode;
  out.support = cycle.support;
  out.phase = cycle.phase;
  out.step_count = step_count_;
  out.forward_mps = stage_ == Stage::kWalk ? speeds_.forward_mps : 0.0;
  out.left_mps = stage_ == Stage::kWalk ? speeds_.left_mps : 0.0;
  out.turn_rad_s = stage_ == Stage::kWalk ? speeds_.turn_rad_s : 0.0;
  out.reference_pitch_rad = parameters_.torso_pitch_rad;
  out.reference_roll_rad = 0.0;
  out.odometry = odometry_;
  set_stiffness(parameters_.leg_stiffness, parameters_.arm_stiffness, parameters_.head_stiffness, out);
  if (out.standing_up) return out;

  // 2. The balance controller (it may move the swing foot's landing place).
  if (balance != nullptr) out.balance = balance->update(balance_input(sensors, out));

  // 3. Where the feet are, then the joints.
  const FeetAtPhase feet = place_feet(cycle.phase, cycle.kick_left, out.balance);
  out.position_rad = joints_for(feet.places, feet.left_lift_m, feet.right_lift_m, feet.sway_left_m, out);
  out.left_foot_height_m = feet.left_lift_m;
  out.right_foot_height_m = feet.right_lift_m;
  out.feet = feet.places;
  out.sway_left_m = feet.sway_left_m;

  // 4. The balance offsets, then the joint limits.
  add_balance_and_clamp(out);
  return out;
}

}  // namespace naoloop::walk
