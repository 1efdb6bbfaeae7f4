// The walk's odometry with its heading from the gyro. A walking engine's own odometry integrates
// what its gait commands; a NAO's feet slip about their vertical axis, so a commanded turn is only
// partly done (on the physics NAO the preview walk's turns came out at about half: 2.3 rad reported
// for 1.0 rad turned over 10 s of a simulated match), and a robot whose localization takes the
// commanded turn for the real one loses its heading. Here each cycle's translation is the engine's
// (in the torso's own frame, where the feet put it), scaled by the share of its steps the feet make
// over the floor (odometry_scale.h), and each cycle's turn is the gyro's yaw rate about the vertical,
// less its bias, learned while the robot stands.
//
// Frames: the odometry frame of walking_engine.h (the floor, x along the torso at the start, z up);
// the gyro's rates about the torso's x, y, z; roll and pitch the inertial board's (Z-Y-X Euler
// angles against gravity). Yaw rate about the vertical: (w_y sin(roll) + w_z cos(roll)) / cos(pitch).
#pragma once

#include <array>
#include <optional>

#include "motion/walk/odometry_scale.h"
#include "motion/walk/walking_engine.h"

namespace naoloop::walk {

struct GyroOdometryParameters {
  // The bias follows the gyro's yaw rate with this time constant while the robot stands (a NAO's
  // gyro bias drifts with temperature over minutes; 2 s averages the noise of a 0.005 rad/s gyro
  // down to 0.0003 rad/s at 100 Hz).
  double bias_time_constant_s = 2.0;
  OdometryScale step_scale;  // the engine's (WalkingEngine::odometry_scale)
};

class GyroOdometry {
 public:
  explicit GyroOdometry(const GyroOdometryParameters& parameters = {}) : parameters_(parameters) {}

  // One cycle: the engine's odometry now (since its start), the gyro and tilt of the cycle, its
  // length, and whether the robot stands still (no step, nothing commanded). Returns the pose since
  // the first update. Non-finite inputs leave the pose as it was.
  WalkOdometry update(const WalkOdometry& engine, const std::array<double, 3>& gyro_rad_s, double roll_rad,
                      double pitch_rad, double dt_s, bool standing);
  // A cycle whose motion does not count (the robot lies): the engine's pose is noted, the pose held.
  WalkOdometry hold(const WalkOdometry& engine);
  // The engine started again (its odometry from zero): its next pose moves nothing.
  void engine_restarted() { last_engine_.reset(); }
  const WalkOdometry& pose() const { return pose_; }
  double bias_rad_s() const { return bias_rad_s_; }

 private:
  GyroOdometryParameters parameters_;
  std::optional<WalkOdometry> last_engine_;
  WalkOdometry pose_;
  double bias_rad_s_ = 0.0;
};

}  // namespace naoloop::walk
