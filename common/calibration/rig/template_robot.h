// A simulated NAO standing with both feet fixed in the calibration template: the robot side of the
// test rig behind the sensing service's `sim` backend.
//
// REQUIRES  the robot model (kinematics::NaoModel), the template's feet placement, hidden true
//           calibration parameters (from a seed or a file; never published), a noise model.
// PROVIDES  per motion cycle: measured joint angles and inertial readings, as a real NAO's would be;
//           the true pose of each camera (for rendering its image); whether it is still moving.
//
// Physics, per cycle of dt:
//   * Joint targets are measured angles (the controller servos on the encoders). Commanded angles
//     ramp towards them at the joint speed limit (through an approach point first, when commanded
//     so); after arrival the body settles for settle_time_s with a decaying sway.
//   * True angles theta = commanded + offset (+ sway), then projected to the nearest configuration
//     in which both soles stay at their template places (the template is rigid, the legs comply):
//     minimum-norm change of the 11 leg degrees of freedom (the two HipYawPitch joints share one
//     motor) that closes the loop, by damped Newton steps.
//   * Measured angle = theta - offset + backlash + encoder noise, quantised to the 12-bit encoder.
//     Backlash is a hysteresis of +-b_j per joint (b_j drawn from the seed around backlash_rad, within
//     +-backlash_spread of it; HipYawPitch: one motor, one reading, one value): the gear rests on the side of
//     the last approach direction, pushed towards the side the gravity load presses it to.
//   * Inertial torso angles = true torso roll/pitch in the feet frame + hidden offset + noise; gyro
//     from the torso's rotation rate; accelerometer = gravity's reaction in the torso frame.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

#include "calibration/core/parameters.h"
#include "calibration/rig/sensor_readings.h"
#include "platform/kinematics/nao_model.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::rig {

struct TemplateRobotOptions {
  SensorNoiseModel noise;
  double backlash_rad = 0.0026;       // typical hysteresis half-width (0.15 deg)
  double backlash_spread = 0.6;       // per joint: backlash_rad * (1 + spread * u), u uniform in [-1, 1]
  double backlash_load_weight = 0.6;  // 0: approach direction only, 1: gravity load only
  double leg_speed_rad_s = 0.6;       // joint speed limits while moving
  double head_speed_rad_s = 1.2;
  double settle_time_s = 0.5;         // after arrival, until `moving` clears
  double sway_amplitude_rad = 0.004;  // initial sway after a motion, decays over settle_time_s
  // Hidden offset ranges when drawn from the seed (uniform in +-range).
  double joint_offset_range_rad = 0.052;   // 3 deg
  double camera_offset_range_rad = 0.035;  // 2 deg
  double imu_offset_range_rad = 0.0175;    // 1 deg
};

// The hidden calibration parameters a seed gives a simulated robot (uniform in +-range per
// parameter, the right HipYawPitch delta 0): the template robot's, and those of any other simulated
// NAO that should be the same robot (the physics backend's cameras).
calibration::ParamVector draw_hidden_parameters(std::uint64_t seed, const TemplateRobotOptions& options = {});

class TemplateRobot {
 public:
  // Hidden parameters drawn from `seed`.
  TemplateRobot(const kinematics::NaoModel& model, const kinematics::FeetPlacement& feet, std::uint64_t seed,
                const TemplateRobotOptions& options = {});
  // Hidden parameters given (rad, calibration::Param order).
  TemplateRobot(const kinematics::NaoModel& model, const kinematics::FeetPlacement& feet,
                const calibration::ParamVector& hidden_rad, std::uint64_t seed,
                const TemplateRobotOptions& options = {});

  // New joint targets, as measured angles in wire order (arms and hands follow too).
  void command(const std::array<double, robot::kNumJoints>& target_measured_rad);
  // The same, each joint first to its target minus approach_rad[i], then on to the target without
  // settling between (the backlash then rests on the side it came from).
  void command(const std::array<double, robot::kNumJoints>& target_measured_rad,
               const std::array<double, robot::kNumJoints>& approach_rad);
  // The standing pose (the stance the robot holds in the template at start).
  const std::array<double, robot::kNumJoints>& standing_targets() const { return standing_; }

  void step(double dt_s);
  bool moving() const { return moving_; }

  JointReading read_joints();
  InertialReading read_inertial();

  // True pose of a camera's optical frame in the feet frame (the test rig renders its image from it).
  kinematics::Transformd optical_in_feet(kinematics::CameraId camera) const;
  kinematics::Transformd torso_in_feet() const { return torso_in_feet_; }
  // Largest remaining foot constraint error of the last projection (m or rad).
  double loop_residual() const { return loop_residual_; }

  // Test rig only: the hidden parameters. The station never sees them; the demo compares with them
  // after the calibration.
  const calibration::ParamVector& hidden_parameters_rad() const { return hidden_; }
  // Test rig only: each wire joint's backlash half-width b_j (0 for arms and hands).
  const std::array<double, robot::kNumJoints>& hidden_backlash_rad() const { return backlash_; }
  // Test rig only: the reading error b_j * side that backlash adds to wire joint `wire` when it last
  // approached its target with `approach_sign` (+1 from below) in a pose with these torso angles (feet
  // frame) and true head pitch.
  double backlash_reading_error_rad(std::size_t wire, double approach_sign, double torso_roll_rad,
                                    double torso_pitch_rad, double head_pitch_rad) const;

 private:
  void update_true_configuration(double dt_s);
  double gaussian(double sigma) { return sigma * normal_(rng_); }

  const kinematics::NaoModel& model_;
  kinematics::FeetPlacement feet_;
  TemplateRobotOptions options_;
  calibration::ParamVector hidden_{};
  std::array<double, robot::kNumJoints> backlash_{};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};

  std::array<double, robot::kNumJoints> standing_{};
  std::array<double, robot::kNumJoints> target_{};
  std::array<double, robot::kNumJoints> via_{};  // on the way to target_ while via_pending_
  bool via_pending_ = false;
  std::array<double, robot::kNumJoints> commanded_{};
  std::array<double, robot::kNumJoints> approach_sign_{};  // +1 / -1: last direction of motion
  std::array<double, robot::kNumJoints> true_{};           // true angles, wire order (legs: projected)
  double right_hyp_true_ = 0.0;                            // true RHipYawPitch
  kinematics::Transformd torso_in_feet_;
  kinematics::Transformd previous_torso_in_feet_;
  std::array<double, 3> gyro_rad_s_{};
  bool moving_ = false;
  double settle_left_s_ = 0.0;
  double sway_phase_ = 0.0;
  double loop_residual_ = 0.0;
  std::array<double, 2> imu_bias_drift_{};
  std::array<double, 3> gyro_bias_rad_s_{};
};

// Reads hidden parameters from YAML: `offsets_deg: {LHipRoll: 1.5, TopCameraY: -0.8, ...}` with the
// calibration's parameter names, each within +-30 deg; absent ones are 0. Throws util::InputError
// naming the file and the key.
// Test rig: the reading error b * side of wire joint `wire` with half-width `half_width_rad` (the
// robot's own physics, as TemplateRobot::backlash_reading_error_rad()).
double backlash_reading_error_rad(double half_width_rad, std::size_t wire, double approach_sign,
                                  double torso_roll_rad, double torso_pitch_rad, double head_pitch_rad,
                                  double load_weight = TemplateRobotOptions{}.backlash_load_weight);

// The file may also hold `backlash_deg: {LKneePitch: 0.2, ...}` (wire joint names), read by
// load_hidden_backlash(); absent joints are 0.
calibration::ParamVector load_hidden_parameters(const std::string& path);
std::array<double, robot::kNumJoints> load_hidden_backlash(const std::string& path);

}  // namespace naoloop::rig
