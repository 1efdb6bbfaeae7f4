#include "calibration/rig/template_robot.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/kinematics/stance_ik.h"
#include "platform/util/angles.h"

namespace naoloop::rig {
namespace {

using calibration::Param;
using kinematics::Transformd;
using robot::index;
using robot::Joint;

constexpr double kGravity_m_s2 = 9.80665;
constexpr double kMaxHiddenOffsetDeg = 30.0;  // a hidden-parameters file sets at most +-30 deg
constexpr int kLegDof = 11;                   // shared HipYawPitch + 5 per leg

// Wire indices of the kinematics' leg arrays (element 0 of both legs: the shared HipYawPitch).
constexpr std::array<std::size_t, 6> kLeftWire = {index(Joint::kLHipYawPitch), index(Joint::kLHipRoll),
                                                  index(Joint::kLHipPitch),    index(Joint::kLKneePitch),
                                                  index(Joint::kLAnklePitch),  index(Joint::kLAnkleRoll)};
constexpr std::array<std::size_t, 6> kRightWire = {index(Joint::kLHipYawPitch), index(Joint::kRHipRoll),
                                                   index(Joint::kRHipPitch),    index(Joint::kRKneePitch),
                                                   index(Joint::kRAnklePitch),  index(Joint::kRAnkleRoll)};

// The calibration parameter holding each wire joint's offset, or -1.
int offset_param(std::size_t wire) {
  switch (static_cast<Joint>(wire)) {
    case Joint::kHeadYaw:
      return calibration::kHeadYaw;
    case Joint::kHeadPitch:
      return calibration::kHeadPitch;
    case Joint::kLHipYawPitch:
      return calibration::kHipYawPitch;
    case Joint::kLHipRoll:
      return calibration::kLHipRoll;
    case Joint::kLHipPitch:
      return calibration::kLHipPitch;
    case Joint::kLKneePitch:
      return calibration::kLKneePitch;
    case Joint::kLAnklePitch:
      return calibration::kLAnklePitch;
    case Joint::kLAnkleRoll:
      return calibration::kLAnkleRoll;
    case Joint::kRHipRoll:
      return calibration::kRHipRoll;
    case Joint::kRHipPitch:
      return calibration::kRHipPitch;
    case Joint::kRKneePitch:
      return calibration::kRKneePitch;
    case Joint::kRAnklePitch:
      return calibration::kRAnklePitch;
    case Joint::kRAnkleRoll:
      return calibration::kRAnkleRoll;
    default:
      return -1;
  }
}

bool is_leg(std::size_t wire) {
  return wire >= index(Joint::kLHipYawPitch) && wire <= index(Joint::kRAnkleRoll);
}
bool is_head(std::size_t wire) { return wire <= index(Joint::kHeadPitch); }

// Leg degrees of freedom <-> wire angles.
std::array<double, kLegDof> leg_dof(const std::array<double, robot::kNumJoints>& wire) {
  std::array<double, kLegDof> x{};
  for (int i = 0; i < 6; ++i) x[i] = wire[kLeftWire[i]];
  for (int i = 1; i < 6; ++i) x[5 + i] = wire[kRightWire[i]];
  return x;
}

void set_leg_dof(const std::array<double, kLegDof>& x, std::array<double, robot::kNumJoints>& wire) {
  for (int i = 0; i < 6; ++i) wire[kLeftWire[i]] = x[i];
  for (int i = 1; i < 6; ++i) wire[kRightWire[i]] = x[5 + i];
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// Gravity pushes a joint's gear to one side: a load figure in [-1, 1] per joint (sign = side).
double gravity_load(std::size_t wire, double torso_roll, double torso_pitch, double head_pitch) {
  switch (static_cast<Joint>(wire)) {
    case Joint::kHeadPitch:
      return std::clamp(0.6 + std::sin(head_pitch), -1.0, 1.0);  // the head tips forward
    case Joint::kLKneePitch:
    case Joint::kRKneePitch:
      return 1.0;  // the body's weight bends the knees
    case Joint::kLHipPitch:
    case Joint::kRHipPitch:
      return std::clamp(-4.0 * std::sin(torso_pitch), -1.0, 1.0);
    case Joint::kLAnklePitch:
    case Joint::kRAnklePitch:
      return std::clamp(-0.3 - 4.0 * std::sin(torso_pitch), -1.0, 1.0);
    case Joint::kLHipRoll:
    case Joint::kRHipRoll:
    case Joint::kLAnkleRoll:
    case Joint::kRAnkleRoll:
      return std::clamp(4.0 * std::sin(torso_roll), -1.0, 1.0);
    default:
      return 0.0;
  }
}

}  // namespace

calibration::ParamVector draw_hidden_parameters(std::uint64_t seed, const TemplateRobotOptions& options) {
  std::mt19937_64 rng(seed ^ 0x5bd1e995ULL);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  calibration::ParamVector p{};
  for (int i = 0; i < calibration::kNumParams; ++i) {
    if (i == calibration::kRHipYawPitchDelta) continue;  // one rigid linkage by default
    const double range = calibration::is_camera_param(i) ? options.camera_offset_range_rad
                         : calibration::is_imu_param(i)  ? options.imu_offset_range_rad
                                                         : options.joint_offset_range_rad;
    p[i] = range * u(rng);
  }
  return p;
}

TemplateRobot::TemplateRobot(const kinematics::NaoModel& model, const kinematics::FeetPlacement& feet,
                             std::uint64_t seed, const TemplateRobotOptions& options)
    : TemplateRobot(model, feet, draw_hidden_parameters(seed, options), seed, options) {}

TemplateRobot::TemplateRobot(const kinematics::NaoModel& model, const kinematics::FeetPlacement& feet,
                             const calibration::ParamVector& hidden_rad, std::uint64_t seed,
                             const TemplateRobotOptions& options)
    : model_(model), feet_(feet), options_(options), hidden_(hidden_rad), rng_(seed) {
  for (double v : hidden_) {
    if (!std::isfinite(v)) throw std::invalid_argument("hidden parameter is not finite");
  }
  // The nominal stance in the template, commanded as measured angles.
  standing_ = robot::standing_pose_rad();
  kinematics::StancePose pose;
  const auto stance = kinematics::solve_stance(model_, feet_, pose);
  for (const auto& [name, angle] : stance.joint_angles_rad()) {
    if (auto i = robot::joint_index(name)) standing_[*i] = angle;
  }
  target_ = standing_;
  commanded_ = standing_;
  // Per-joint backlash from its own stream of the seed, so the other draws stay as they were.
  std::mt19937_64 wear(seed ^ 0x8a5cd789635d2dffULL);
  std::uniform_real_distribution<double> spread(-1.0, 1.0);
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const double u = spread(wear);
    if (is_leg(i) || is_head(i))
      backlash_[i] = std::max(0.0, options_.backlash_rad * (1.0 + options_.backlash_spread * u));
  }
  std::uniform_int_distribution<int> coin(0, 1);
  for (double& s : approach_sign_) s = coin(rng_) ? 1.0 : -1.0;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& b : gyro_bias_rad_s_) b = options_.noise.gyro_bias_max_rad_s * u(rng_);
  update_true_configuration(0.0);
  previous_torso_in_feet_ = torso_in_feet_;
}

void TemplateRobot::command(const std::array<double, robot::kNumJoints>& target_measured_rad) {
  command(target_measured_rad, {});
}

void TemplateRobot::command(const std::array<double, robot::kNumJoints>& target_measured_rad,
                            const std::array<double, robot::kNumJoints>& approach_rad) {
  for (std::size_t i = 0; i < target_measured_rad.size(); ++i) {
    if (!std::isfinite(target_measured_rad[i]) || !std::isfinite(approach_rad[i])) {
      throw std::invalid_argument("joint target or approach of " + std::string(robot::kJointNames[i]) +
                                  " is not finite");
    }
  }
  via_pending_ = false;
  for (std::size_t i = 0; i < target_measured_rad.size(); ++i) {
    const auto limits = robot::joint_limits(static_cast<Joint>(i));
    target_[i] = std::clamp(target_measured_rad[i], limits.lower_rad, limits.upper_rad);
    via_[i] = std::clamp(target_[i] - approach_rad[i], limits.lower_rad, limits.upper_rad);
    via_pending_ = via_pending_ || via_[i] != target_[i];
  }
  moving_ = true;
}

void TemplateRobot::step(double dt_s) {
  bool arrived = true;
  double fastest = 0.0;
  const std::array<double, robot::kNumJoints>& goal = via_pending_ ? via_ : target_;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const double speed = is_head(i) ? options_.head_speed_rad_s : options_.leg_speed_rad_s;
    const double delta = goal[i] - commanded_[i];
    const double move = std::clamp(delta, -speed * dt_s, speed * dt_s);
    if (std::abs(move) > 1e-12) {
      approach_sign_[i] = move > 0 ? 1.0 : -1.0;
      fastest = std::max(fastest, std::abs(move) / std::max(dt_s, 1e-9));
    }
    commanded_[i] += move;
    if (std::abs(goal[i] - commanded_[i]) > 1e-12) arrived = false;
  }
  if (arrived && via_pending_) {  // through the approach point: on to the target, no settling
    via_pending_ = false;
    arrived = false;
  }
  if (!arrived) {
    settle_left_s_ = options_.settle_time_s;
    moving_ = true;
  } else if (settle_left_s_ > 0.0) {
    settle_left_s_ = std::max(0.0, settle_left_s_ - dt_s);
    if (settle_left_s_ == 0.0) moving_ = false;
  } else {
    moving_ = false;
  }
  sway_phase_ += 2.0 * M_PI * 3.0 * dt_s;  // a 3 Hz body sway while settling
  update_true_configuration(dt_s);
  (void)fastest;
}

void TemplateRobot::update_true_configuration(double dt_s) {
  // Desired true angles: the servos hold commanded + offset; the body sways while settling.
  const double sway =
      options_.settle_time_s > 0.0
          ? options_.sway_amplitude_rad * (settle_left_s_ / options_.settle_time_s) * std::sin(sway_phase_)
          : 0.0;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const int p = offset_param(i);
    true_[i] = commanded_[i] + (p >= 0 ? hidden_[p] : 0.0);
  }
  true_[index(Joint::kLAnkleRoll)] += sway;
  true_[index(Joint::kRAnkleRoll)] += sway;
  true_[index(Joint::kLAnklePitch)] += 0.5 * sway;
  true_[index(Joint::kRAnklePitch)] += 0.5 * sway;
  const double delta_hyp = hidden_[calibration::kRHipYawPitchDelta];

  // Close the loop: the nearest leg configuration with both soles in the template.
  auto right_sole_error = [&](const std::array<double, kLegDof>& x) {
    std::array<double, 6> left{}, right{};
    for (int i = 0; i < 6; ++i) left[i] = x[i];
    right[0] = x[0] + delta_hyp;
    for (int i = 1; i < 6; ++i) right[i] = x[5 + i];
    const Transformd torso =
        feet_.left_sole_in_feet * model_.torso_in_sole(kinematics::Leg::kLeft, left.data());
    const Transformd rsole = torso * model_.sole_in_torso(kinematics::Leg::kRight, right.data());
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = rsole.translation - feet_.right_sole_in_feet.translation;
    e.tail<3>() = rotation_log(feet_.right_sole_in_feet.rotation.transpose() * rsole.rotation);
    return e;
  };
  std::array<double, kLegDof> x = leg_dof(true_);
  Eigen::Matrix<double, 6, 1> e = right_sole_error(x);
  for (int iteration = 0; iteration < 8 && e.norm() > 1e-12; ++iteration) {
    Eigen::Matrix<double, 6, kLegDof> jacobian;
    for (int k = 0; k < kLegDof; ++k) {
      auto xp = x;
      xp[k] += 1e-7;
      jacobian.col(k) = (right_sole_error(xp) - e) / 1e-7;
    }
    const Eigen::Matrix<double, 6, 6> jjt =
        jacobian * jacobian.transpose() + 1e-12 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, kLegDof, 1> step = -jacobian.transpose() * jjt.ldlt().solve(e);
    for (int k = 0; k < kLegDof; ++k) x[k] += step(k);
    e = right_sole_error(x);
  }
  loop_residual_ = e.cwiseAbs().maxCoeff();
  set_leg_dof(x, true_);
  right_hyp_true_ = x[0] + delta_hyp;

  std::array<double, 6> left{};
  for (int i = 0; i < 6; ++i) left[i] = x[i];
  previous_torso_in_feet_ = torso_in_feet_;
  torso_in_feet_ = feet_.left_sole_in_feet * model_.torso_in_sole(kinematics::Leg::kLeft, left.data());
  if (dt_s > 0.0) {
    const Eigen::Vector3d w =
        rotation_log(previous_torso_in_feet_.rotation.transpose() * torso_in_feet_.rotation) / dt_s;
    for (int k = 0; k < 3; ++k) gyro_rad_s_[k] = w(k);
  }
}

JointReading TemplateRobot::read_joints() {
  const Eigen::Vector2d rp = kinematics::roll_pitch_from_up(torso_in_feet_.rotation);
  JointReading out;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const int p = offset_param(i);
    const double backlash =
        backlash_reading_error_rad(i, approach_sign_[i], rp(0), rp(1), true_[index(Joint::kHeadPitch)]);
    const double raw =
        true_[i] - (p >= 0 ? hidden_[p] : 0.0) + backlash + gaussian(options_.noise.encoder_noise_rad);
    out.position_rad[i] =
        std::round(raw / options_.noise.encoder_resolution_rad) * options_.noise.encoder_resolution_rad;
    out.commanded_rad[i] = target_[i];
    out.current_a[i] = static_cast<float>((is_leg(i) ? 0.25 : 0.05) + std::abs(gaussian(0.01)));
    out.temperature_c[i] = 38.0f;
  }
  out.moving = moving_;
  return out;
}

InertialReading TemplateRobot::read_inertial() {
  const Eigen::Vector2d rp = kinematics::roll_pitch_from_up(torso_in_feet_.rotation);
  InertialReading out;
  out.torso_roll_rad = rp(0) + hidden_[calibration::kImuRoll] + gaussian(options_.noise.imu_angle_noise_rad);
  out.torso_pitch_rad =
      rp(1) + hidden_[calibration::kImuPitch] + gaussian(options_.noise.imu_angle_noise_rad);
  for (int k = 0; k < 3; ++k) {
    out.gyro_rad_s[k] = gyro_rad_s_[k] + gyro_bias_rad_s_[k] + gaussian(options_.noise.gyro_noise_rad_s);
  }
  const Eigen::Vector3d up_in_torso = torso_in_feet_.rotation.transpose() * Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 3; ++k) {
    out.accel_m_s2[k] = kGravity_m_s2 * up_in_torso(k) + gaussian(options_.noise.accel_noise_m_s2);
  }
  return out;
}

double backlash_reading_error_rad(double half_width_rad, std::size_t wire, double approach_sign,
                                  double torso_roll_rad, double torso_pitch_rad, double head_pitch_rad,
                                  double load_weight) {
  if (!(is_leg(wire) || is_head(wire))) return 0.0;
  const double load = gravity_load(wire, torso_roll_rad, torso_pitch_rad, head_pitch_rad);
  const double w = load_weight * std::abs(load);
  const double side = std::clamp((1.0 - w) * approach_sign + w * (load >= 0 ? 1.0 : -1.0), -1.0, 1.0);
  return half_width_rad * side;
}

double TemplateRobot::backlash_reading_error_rad(std::size_t wire, double approach_sign,
                                                 double torso_roll_rad, double torso_pitch_rad,
                                                 double head_pitch_rad) const {
  return rig::backlash_reading_error_rad(backlash_[wire], wire, approach_sign, torso_roll_rad,
                                         torso_pitch_rad, head_pitch_rad, options_.backlash_load_weight);
}

Transformd TemplateRobot::optical_in_feet(kinematics::CameraId camera) const {
  const double head[2] = {true_[index(Joint::kHeadYaw)], true_[index(Joint::kHeadPitch)]};
  const double* correction = calibration::camera_correction(hidden_.data(), camera);
  return torso_in_feet_ * model_.optical_in_torso(camera, head, correction);
}

calibration::ParamVector load_hidden_parameters(const std::string& path) {
  const config::Fields root = config::YamlFile::load(path).root();
  root.allow_only({"offsets_deg", "backlash_deg"});
  const config::Fields offsets = root.map("offsets_deg");
  calibration::ParamVector p{};
  for (const std::string& name : offsets.keys()) {
    const auto param = calibration::param_from_name(name);
    if (!param) throw offsets.error(name, "unknown parameter (see calibration/parameters.h for the names)");
    p[*param] = util::deg_to_rad(
        offsets.number(name, config::Range::closed(-kMaxHiddenOffsetDeg, kMaxHiddenOffsetDeg)));
  }
  return p;
}

std::array<double, robot::kNumJoints> load_hidden_backlash(const std::string& path) {
  const config::Fields root = config::YamlFile::load(path).root();
  root.allow_only({"offsets_deg", "backlash_deg"});
  std::array<double, robot::kNumJoints> b{};
  if (!root.has("backlash_deg")) return b;
  const config::Fields backlash = root.map("backlash_deg");
  for (const std::string& name : backlash.keys()) {
    const auto joint = robot::joint_index(name);
    if (!joint) throw backlash.error(name, "unknown joint (wire names, robot/nao_joints.h)");
    b[*joint] = util::deg_to_rad(backlash.number(name, config::Range::closed(0.0, kMaxHiddenOffsetDeg)));
  }
  return b;
}

}  // namespace naoloop::rig
