// The walking-engine interface: what the stability service, the experiments and the tools drive,
// one cycle at a time, whichever engine they picked by name (make_walking_engine(),
// motion/walk_engines/engine_factory.h): Walk2014's open-loop gait ("walk2014", walk_engine.h) or the
// ZMP preview-control walk ("preview", motion/preview_walk/preview_walk_engine.h). Every engine calls a
// balance controller (common/motion/stability) each cycle and adds its offsets to the targets.
//
// FRAMES
//   torso      the body frame: x forward, y left, z up (kinematics/nao_model.h).
//   odometry   the ground frame of the engine's start: origin on the floor below the hip centre when the
//              engine started, x forward along the torso's heading then, y left, z up; theta
//              counter-clockwise seen from above. WalkOdometry is the torso's ground pose in it, as the
//              engine itself estimates it (its own foot placements, no ground truth).
//   walk ground  the preview engine's planning frame (zmp_reference.h) is the odometry frame.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "motion/stability/balance_controller.h"
#include "motion/walk/gait_step.h"
#include "motion/walk/odometry_scale.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::walk {

struct WalkOdometry {
  double x_m = 0, y_m = 0, theta_rad = 0;  // since start, odometry frame
};

// The ZMP and CoM an engine plans and measures, in the odometry frame (floor plane, m).
struct ZmpState {
  bool valid = false;                       // false: the engine does not plan a ZMP (walk2014)
  std::array<double, 2> com_m{};            // the CoM the engine commands (its cart-table model)
  std::array<double, 2> reference_m{};      // the planned ZMP now
  std::array<double, 2> model_m{};          // the model's ZMP (the preview controller's output)
  bool measured_valid = false;              // enough foot pressure for a centre of pressure
  std::array<double, 2> measured_m{};       // centre of pressure of the FSRs, through the planned feet
  std::array<double, 2> kinematic_com_m{};  // the CoM through the measured joints from the planned support
  std::array<double, 2>
      observed_com_m{};  // the state observer's CoM (kinematic CoM and CoP, delay compensated)
  std::array<double, 2> observed_zmp_m{};  // the observer's ZMP
  std::uint64_t capture_steps = 0;         // landings moved by the capture-point step adjustment so far
  std::array<double, 3> left_foot{}, right_foot{};  // the soles' planned ground poses: x, y (m), yaw (rad)
};

struct WalkRequest {
  stability::MotionMode mode = stability::MotionMode::kStand;
  double forward_mps = 0, left_mps = 0, turn_rad_s = 0;  // clamped to the engine's limits
  enum class KickFoot { kLeft, kRight } kick_foot = KickFoot::kLeft;
};

struct WalkSensors {
  double dt_s = 0.012;
  std::array<double, robot::kNumJoints> joint_position_rad{};
  std::array<double, 8> fsr_kg{};
  std::array<double, 3> gyro_rad_s{};
  double torso_roll_rad = 0, torso_pitch_rad = 0;
};

struct WalkOutput {
  std::array<double, robot::kNumJoints> position_rad{};  // joint targets incl. the balance adjustment
  std::array<double, robot::kNumJoints> stiffness{};
  stability::MotionMode mode = stability::MotionMode::kStand;
  stability::SupportFoot support = stability::SupportFoot::kBoth;
  double phase = 0;
  std::uint64_t step_count = 0;
  double forward_mps = 0, left_mps = 0, turn_rad_s = 0;    // current (after acceleration limits)
  double left_foot_height_m = 0, right_foot_height_m = 0;  // commanded swing heights
  double reference_roll_rad = 0, reference_pitch_rad = 0;
  stability::BalanceAdjustment balance;  // as applied
  // Added: the state behind the targets.
  bool standing_up = false;  // still interpolating to the stand pose
  int clamped_joints = 0;    // targets clamped to the joint limits this cycle
  double ik_residual = 0;    // of the leg IK (m / rad)
  FeetPlaces feet;           // current foot places (offsets from the stand places, H frame)
  double sway_left_m = 0;    // lateral torso shift in H (sway or kick shift)
  WalkOdometry odometry;     // the engine's own estimate of where the torso went since its start
  ZmpState zmp;              // engines that plan the ZMP fill it (valid = true)
};

class WalkingEngine {
 public:
  virtual ~WalkingEngine() = default;
  virtual std::string name() const = 0;  // "walk2014", "preview"
  // Takes effect at the engine's next step boundary. An engine that cannot kick stands instead and
  // says so in its header.
  virtual void request(const WalkRequest& request) = 0;
  // One cycle: stands up from whatever pose the joints are in (first call), then follows the request.
  virtual WalkOutput step(const WalkSensors& sensors,
                          stability::BalanceController* balance /* may be null */) = 0;
  // The stand pose the engine stands in (wire order).
  virtual const std::array<double, robot::kNumJoints>& stand_pose_rad() const = 0;
  // The share of its planned steps the feet make over the floor (odometry_scale.h), from its
  // configuration; 1 for an engine whose steps were not measured.
  virtual OdometryScale odometry_scale() const { return {}; }
};

}  // namespace naoloop::walk
