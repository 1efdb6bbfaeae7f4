#include "motion/preview_walk/preview_walk_engine.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "motion/preview_walk/capture_step.h"
#include "motion/walk/joint_targets.h"

namespace naoloop::preview_walk {
namespace {

using stability::MotionMode;
using stability::SupportFoot;

Eigen::Vector2d rotated(double yaw_rad, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double mean_yaw(double a, double b) { return a + 0.5 * std::remainder(b - a, 2 * M_PI); }

double smooth_step(double s) { return 0.5 * (1.0 - std::cos(M_PI * std::clamp(s, 0.0, 1.0))); }

// The sole's support polygon contains `p` (ground frame).
bool inside_sole(const FootPose& sole, bool left, const FootOutline& outline, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = rotated(-sole.yaw_rad, p - sole.position_m.head<2>());
  const double y_left = left ? outline.outer_m : outline.inner_m;
  const double y_right = left ? outline.inner_m : outline.outer_m;
  return local.x() <= outline.front_m && local.x() >= -outline.back_m && local.y() <= y_left &&
         local.y() >= -y_right;
}

}  // namespace

PreviewWalkEngine::PreviewWalkEngine(const kinematics::NaoModel& model, PreviewWalkParameters parameters)
    : parameters_(parameters),
      ik_(model),
      hip_half_width_m_(0.5 *
                        (model.robot().joint(kinematics::kLeftLegJointNames[0]).origin.translation.y() -
                         model.robot().joint(kinematics::kRightLegJointNames[0]).origin.translation.y())),
      queue_(parameters, hip_half_width_m_),
      joint_limits_(walk::joint_limits_of(model.robot())) {
  const auto& robot = model.robot();
  hip_centre_in_torso_ = 0.5 * (robot.joint(kinematics::kLeftLegJointNames[0]).origin.translation +
                                robot.joint(kinematics::kRightLegJointNames[0]).origin.translation);
  const Eigen::Vector2d com = queue_.stance_zmp(stance_);
  hip_at_start_ = com - Eigen::Vector2d(parameters_.com_forward_m, 0.0);
  const walk::LegIkResult legs = ik_.solve(sole_in_torso(queue_.foot_of(stance_, true), hip_at_start_, 0.0),
                                           sole_in_torso(queue_.foot_of(stance_, false), hip_at_start_, 0.0));
  if (!legs.converged) {
    throw std::runtime_error("preview walk: the stand pose (hip height " +
                             std::to_string(parameters_.hip_height_m) + " m) is out of the legs' reach");
  }
  last_legs_ = legs.angles;
  stand_pose_ = robot::standing_pose_rad();
  for (const auto& [joint, angle_rad] : parameters_.stand_upper_body_rad) {
    stand_pose_[*robot::joint_index(joint)] = angle_rad;  // names checked when the file was read
  }
  walk::write_legs(legs.angles, stand_pose_);
}

void PreviewWalkEngine::request(const walk::WalkRequest& request) { request_ = request; }

kinematics::Transformd PreviewWalkEngine::sole_in_torso(const FootPose& sole, const Eigen::Vector2d& hip,
                                                        double psi_rad) const {
  const Eigen::Vector2d planar = rotated(-psi_rad, sole.position_m.head<2>() - hip);
  const Eigen::Vector3d in_h(planar.x(), planar.y(), sole.position_m.z() - parameters_.hip_height_m);
  const Eigen::Matrix3d torso_in_h =
      Eigen::AngleAxisd(parameters_.torso_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  kinematics::Transformd out;
  out.rotation = torso_in_h.transpose() *
                 Eigen::AngleAxisd(sole.yaw_rad - psi_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation = hip_centre_in_torso_ + torso_in_h.transpose() * in_h;
  return out;
}

WalkCommand PreviewWalkEngine::command() const {
  if (request_.mode != MotionMode::kWalk) return {};
  const PreviewWalkParameters& p = parameters_;
  double hold = std::clamp(-p.heading_gain_per_s * heading_error_rad_, -p.max_heading_correction_rad_s,
                           p.max_heading_correction_rad_s);
  // Anti-windup: a plan turned kMaxPlanDeviation away from the held heading without the robot following
  // (its feet twisting back on the floor) is turned no further.
  constexpr double kMaxPlanDeviation_rad = 0.3;
  const double deviation = std::remainder(planned_yaw_rad_ - held_yaw_rad_, 2 * M_PI);
  if (std::abs(deviation) > kMaxPlanDeviation_rad && deviation * hold > 0.0) hold = 0.0;
  return {std::clamp(request_.forward_mps, -p.max_backward_mps, p.max_forward_mps),
          std::clamp(request_.left_mps, -p.max_left_mps, p.max_left_mps),
          std::clamp(request_.turn_rad_s, -p.max_turn_rad_s, p.max_turn_rad_s) + hold};
}

void PreviewWalkEngine::ensure_gains(double dt_s) {
  if (x_ && std::abs(dt_s - dt_s_) < 1e-12) return;
  if (!std::isfinite(dt_s) || dt_s <= 0.0)
    throw std::invalid_argument("preview walk: the cycle dt_s must be a positive number of seconds");
  PreviewSettings settings;
  settings.cycle_s = dt_s;
  settings.com_height_m = parameters_.com_height_m;
  settings.preview_s = parameters_.preview_s;
  settings.zmp_error_weight = parameters_.zmp_error_weight;
  settings.jerk_weight = parameters_.jerk_weight;
  const PreviewGains gains = solve_preview_gains(settings);
  const Eigen::Vector3d x0 = x_ ? x_->state() : Eigen::Vector3d(queue_.stance_zmp(stance_).x(), 0, 0);
  const Eigen::Vector3d y0 = y_ ? y_->state() : Eigen::Vector3d(queue_.stance_zmp(stance_).y(), 0, 0);
  // The clock keeps its time across a change of cycle.
  if (x_) cycle_ = std::llround(static_cast<double>(cycle_) * dt_s_ / dt_s);
  x_ = std::make_unique<PreviewController>(settings, gains);
  y_ = std::make_unique<PreviewController>(settings, gains);
  x_->reset(x0);
  y_->reset(y0);
  observer_ = std::make_unique<WalkObserver>(parameters_.observer, dt_s, parameters_.com_height_m);
  observer_->reset(x0, y0);
  ref_x_.assign(x_->preview_length() + 1, 0.0);
  ref_y_.assign(x_->preview_length() + 1, 0.0);
  dt_s_ = dt_s;
}

bool PreviewWalkEngine::stand_up(double dt_s, walk::WalkOutput& out) {
  stand_up_time_s_ += dt_s;
  if (stand_up_time_s_ >= parameters_.stand_up_s) return false;
  const double s = smooth_step(parameters_.stand_up_s > 0 ? stand_up_time_s_ / parameters_.stand_up_s : 1.0);
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
    out.position_rad[j] = stand_up_from_[j] + (stand_pose_[j] - stand_up_from_[j]) * s;
  }
  out.standing_up = true;
  out.phase = s;
  return true;
}

void PreviewWalkEngine::advance_stage(double now_s) {
  const bool walk_requested = request_.mode == MotionMode::kWalk;
  if (stage_ == Stage::kStand && walk_requested) {
    queue_.start(stance_, command(), now_s + parameters_.start_s, now_s);
    stage_ = Stage::kWalk;
    adjusted_this_support_ = false;
  }
  if (stage_ != Stage::kWalk) return;
  if (queue_.advance(now_s, command(), !walk_requested)) {
    adjusted_this_support_ = false;
    ++step_count_;
  }
  if (queue_.finished(now_s)) {
    stance_ = queue_.supports().back().stance;
    stage_ = Stage::kStand;
  }
}

// The preview controllers one cycle on, fed the plan's ZMP from now to N cycles ahead.
Eigen::Vector2d PreviewWalkEngine::track_zmp(double now_s, double dt_s) {
  FootstepPlan plan;
  if (stage_ == Stage::kWalk) {
    plan = queue_.zmp_plan();
  } else {
    plan.start_m = queue_.stance_zmp(stance_);
  }
  const ZmpReference reference(std::move(plan));
  for (std::size_t j = 0; j < ref_x_.size(); ++j) {
    const Eigen::Vector2d p = reference.at(now_s + static_cast<double>(j) * dt_s);
    ref_x_[j] = p.x();
    ref_y_[j] = p.y();
  }
  zmp_reference_now_ = {ref_x_[1], ref_y_[1]};  // at t + dt, as the state the step moves to
  const double jerk_x = x_->step(ref_x_);
  return {jerk_x, y_->step(ref_y_)};
}

FeetNow PreviewWalkEngine::feet(double t_s) const {
  if (stage_ == Stage::kWalk) return queue_.feet_at(t_s);
  FeetNow f;
  f.left = queue_.foot_of(stance_, true);
  f.right = queue_.foot_of(stance_, false);
  return f;
}

// The kinematic CoM: the engine's CoM point (com_forward_m ahead of the hip centre, com_height_m up, in
// the level body frame at the planned torso pitch) carried through the measured legs from the planned
// ground pose of each sole on the floor; the mean of both in double support.
Eigen::Vector2d PreviewWalkEngine::kinematic_com_m(const walk::WalkSensors& sensors,
                                                   const FeetNow& feet) const {
  const std::array<kinematics::Transformd, 2> soles =
      ik_.soles_in_torso(walk::read_legs(sensors.joint_position_rad));
  const Eigen::Matrix3d torso_in_h =
      Eigen::AngleAxisd(parameters_.torso_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d com_in_torso =
      hip_centre_in_torso_ +
      torso_in_h.transpose() * Eigen::Vector3d(parameters_.com_forward_m, 0.0,
                                               parameters_.com_height_m - parameters_.hip_height_m);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int foot = 0; foot < 2; ++foot) {
    const bool left = foot == 0;
    if ((left && feet.contact == Contact::kRight) || (!left && feet.contact == Contact::kLeft)) continue;
    const FootPose& sole = left ? feet.left : feet.right;
    kinematics::Transformd ground_sole;
    ground_sole.rotation = Eigen::AngleAxisd(sole.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ground_sole.translation = Eigen::Vector3d(sole.position_m.x(), sole.position_m.y(), 0.0);
    sum += ((ground_sole * soles[static_cast<std::size_t>(foot)].inverse()) * com_in_torso).head<2>();
    ++count;
  }
  return sum / static_cast<double>(count);
}

// The FSRs' centre of pressure through the planned sole poses (none below min_sole_load_kg in all).
std::optional<Eigen::Vector2d> PreviewWalkEngine::measured_zmp_m(const walk::WalkSensors& sensors,
                                                                 const FeetNow& feet) const {
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  double total_kg = 0.0;
  for (int foot = 0; foot < 2; ++foot) {
    const FootPose& sole = foot == 0 ? feet.left : feet.right;
    for (std::size_t i = 0; i < 4; ++i) {
      const double kg = sensors.fsr_kg[4 * foot + i];
      const Eigen::Vector2d local(parameters_.fsr_left_m[i][0],
                                  (foot == 0 ? 1 : -1) * parameters_.fsr_left_m[i][1]);
      moment += kg * (sole.position_m.head<2>() + rotated(sole.yaw_rad, local));
      total_kg += kg;
    }
  }
  if (total_kg <= parameters_.min_sole_load_kg) return std::nullopt;
  return moment / total_kg;
}

// The observer corrected by this cycle's readings; the controllers take `feedback` of its difference.
void PreviewWalkEngine::observe(const walk::WalkSensors& sensors, double now_s) {
  const FeetNow now = feet(now_s);
  if (!observing_) {
    observer_->reset(x_->state(), y_->state());
    observing_ = true;
  }
  kinematic_com_m_ = kinematic_com_m(sensors, now);
  observer_->correct(kinematic_com_m_, measured_zmp_m(sensors, now));
  const double f = parameters_.observer.feedback;
  if (f <= 0.0) return;
  x_->set_state(x_->state() + f * (observer_->x() - x_->state()));
  y_->set_state(y_->state() + f * (observer_->y() - y_->state()));
}

// The observed capture point against the plan's: when the ZMP it needs leaves the support polygon,
// the next landing moves under it (capture_step.h), once per support.
void PreviewWalkEngine::adjust_step(double now_s) {
  if (parameters_.max_step_shift_m <= 0.0 || stage_ != Stage::kWalk || adjusted_this_support_) return;
  const FeetNow now = queue_.feet_at(now_s);
  if (now.contact == Contact::kBoth || queue_.supports().empty()) return;
  const double z = parameters_.com_height_m;
  CoMState2d planned;
  planned.position_m = {x_->state()(0), y_->state()(0)};
  planned.velocity_mps = {x_->state()(1), y_->state()(1)};
  CoMState2d measured;
  measured.position_m = observer_->com_m();
  measured.velocity_mps = observer_->velocity_mps();
  const double w = std::sqrt(kGravity_m_s2 / z);
  const Eigen::Vector2d deviation =
      (measured.position_m + measured.velocity_mps / w) - (planned.position_m + planned.velocity_mps / w);
  const PlannedSupport& support = queue_.supports().front();
  FootOutline outline = parameters_.foot;
  const double margin = parameters_.capture_margin_m;
  outline.front_m += margin, outline.back_m += margin, outline.inner_m += margin, outline.outer_m += margin;
  if (inside_sole(support.foot, support.left, outline, zmp_reference_now_ + deviation)) return;
  const double to_touchdown_s = std::max(0.0, queue_.next_touchdown_s() - now_s);
  const Eigen::Vector2d planned_foot = queue_.next_landing().position_m.head<2>();
  const Eigen::Vector2d moved = adjusted_foot_m(planned_foot, planned, measured, zmp_reference_now_,
                                                to_touchdown_s, z, parameters_.max_step_shift_m);
  queue_.adjust_next_landing(moved - planned_foot, command(), now_s);
  adjusted_this_support_ = true;
  ++capture_steps_;
}

void PreviewWalkEngine::write_state(const FeetNow& feet, const Eigen::Vector2d& hip, double psi, double now_s,
                                    const walk::WalkSensors& sensors, walk::WalkOutput& out) const {
  const bool walking = stage_ == Stage::kWalk;
  out.mode = walking ? MotionMode::kWalk : MotionMode::kStand;
  out.support = feet.contact == Contact::kLeft    ? SupportFoot::kLeft
                : feet.contact == Contact::kRight ? SupportFoot::kRight
                                                  : SupportFoot::kBoth;
  out.phase = std::clamp(feet.phase, 0.0, 1.0);
  out.reference_pitch_rad = parameters_.torso_pitch_rad;
  out.left_foot_height_m = feet.left.position_m.z();
  out.right_foot_height_m = feet.right.position_m.z();
  if (walking && !queue_.supports().empty() && now_s >= queue_.supports().front().start_s) {
    const StancePose& c = queue_.supports().front().change;
    out.forward_mps = c.x_m / parameters_.step_s;
    out.left_mps = 0.5 * c.y_m / parameters_.step_s;
    out.turn_rad_s = 0.5 * c.yaw_rad / parameters_.step_s;
  }
  const Eigen::Vector2d od = hip - hip_at_start_;  // the ground frame's axes are the odometry frame's
  out.odometry = {od.x(), od.y(), std::remainder(psi, 2 * M_PI)};
  walk::ZmpState& z = out.zmp;
  z.valid = true;
  z.com_m = {x_->state()(0), y_->state()(0)};
  z.reference_m = {zmp_reference_now_.x(), zmp_reference_now_.y()};
  z.model_m = {x_->zmp_m(), y_->zmp_m()};
  z.left_foot = {feet.left.position_m.x(), feet.left.position_m.y(), feet.left.yaw_rad};
  z.right_foot = {feet.right.position_m.x(), feet.right.position_m.y(), feet.right.yaw_rad};
  const std::optional<Eigen::Vector2d> measured = measured_zmp_m(sensors, feet);
  z.measured_valid = measured.has_value();
  if (measured) z.measured_m = {measured->x(), measured->y()};
  z.capture_steps = capture_steps_;
  z.kinematic_com_m = {kinematic_com_m_.x(), kinematic_com_m_.y()};
  z.observed_com_m = {observer_->com_m().x(), observer_->com_m().y()};
  z.observed_zmp_m = {observer_->zmp_m().x(), observer_->zmp_m().y()};
}

void PreviewWalkEngine::solve_legs(const FeetNow& feet, const Eigen::Vector2d& hip, double psi,
                                   walk::WalkOutput& out) {
  const walk::LegIkResult legs =
      ik_.solve(sole_in_torso(feet.left, hip, psi), sole_in_torso(feet.right, hip, psi), &last_legs_);
  if (legs.converged) last_legs_ = legs.angles;
  out.ik_residual = legs.max_residual;
  out.position_rad = stand_pose_;
  walk::write_legs(last_legs_, out.position_rad);
}

walk::WalkOutput PreviewWalkEngine::step(const walk::WalkSensors& sensors,
                                         stability::BalanceController* balance) {
  walk::WalkOutput out;
  walk::set_stiffness(parameters_.leg_stiffness, parameters_.arm_stiffness, parameters_.head_stiffness, out);
  out.reference_pitch_rad = parameters_.torso_pitch_rad;
  if (!started_) {
    started_ = true;
    stand_up_from_ = sensors.joint_position_rad;
  }
  ensure_gains(sensors.dt_s);
  if (stage_ == Stage::kStandUp) {
    if (stand_up(sensors.dt_s, out)) return out;
    stage_ = Stage::kStand;
    if (balance != nullptr) balance->reset();
  }
  const double now_s = static_cast<double>(cycle_) * dt_s_;
  // The heading hold (straight walks only): the gyro's yaw rate against the heading the walk holds.
  // ZYX Euler rates: psi' = (w_y sin(roll) + w_z cos(roll)) / cos(pitch), the torso's tilt as measured.
  const double roll = sensors.torso_roll_rad, pitch = sensors.torso_pitch_rad;
  measured_yaw_rad_ += (sensors.gyro_rad_s[1] * std::sin(roll) + sensors.gyro_rad_s[2] * std::cos(roll)) /
                       std::cos(pitch) * sensors.dt_s;
  const bool straight = stage_ == Stage::kWalk && request_.turn_rad_s == 0.0;
  if (!straight) held_yaw_rad_ = measured_yaw_rad_;
  if (!straight) planned_yaw_rad_ = measured_yaw_rad_;
  heading_error_rad_ = std::remainder(measured_yaw_rad_ - held_yaw_rad_, 2 * M_PI);
  advance_stage(now_s);
  observe(sensors, now_s);
  adjust_step(now_s);
  observer_->predict(track_zmp(now_s, dt_s_));
  ++cycle_;
  FeetNow f = feet(now_s + dt_s_);
  const double psi = mean_yaw(f.left.yaw_rad, f.right.yaw_rad);
  // The plan's heading in the gyro's terms (its change since the hold began), for the anti-windup.
  if (stage_ == Stage::kWalk && request_.turn_rad_s == 0.0) {
    planned_yaw_rad_ += std::remainder(psi - last_psi_rad_, 2 * M_PI);
  }
  last_psi_rad_ = psi;
  const Eigen::Vector2d hip =
      Eigen::Vector2d(x_->state()(0), y_->state()(0)) - rotated(psi, {parameters_.com_forward_m, 0.0});
  write_state(f, hip, psi, now_s, sensors, out);
  out.step_count = step_count_;
  if (balance != nullptr) out.balance = balance->update(walk::balance_input(sensors, out));
  // The balance controller's step adjustment (body frame) moves the landing of the foot in the air.
  if (stage_ == Stage::kWalk) {
    queue_.set_landing_shift(rotated(psi, {out.balance.step_forward_m, out.balance.step_left_m}));
    f = feet(now_s + dt_s_);
  }
  solve_legs(f, hip, psi, out);
  walk::add_balance_and_clamp(out, joint_limits_);
  return out;
}

}  // namespace naoloop::preview_walk
