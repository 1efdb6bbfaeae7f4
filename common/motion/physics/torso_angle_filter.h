// AngleX / AngleY (torso roll and pitch) as the NAO's inertial board reports them: a complementary
// filter of the gyro and the accelerometer.
//
// Angles: roll phi about torso x, pitch theta about torso y (positive = leaning forward), Z-Y-X Euler
// angles of the torso against gravity (yaw is not observable and not kept).
// Gyro path, Euler-angle rates from the body rates w = (wx, wy, wz):
//   phi_dot = wx + (wy sin phi + wz cos phi) tan theta,   theta_dot = wy cos phi - wz sin phi
// Accelerometer path, gravity direction from the specific force f (f = +g z_world seen in the torso):
//   phi_acc = atan2(fy, fz),   theta_acc = atan2(-fx, sqrt(fy^2 + fz^2))
// Blend with a = tau / (tau + dt):  angle = a (angle + rate dt) + (1 - a) angle_acc.
// The gyro carries what is faster than tau, the accelerometer what is slower (no drift, and the
// accelerations of walking are averaged out over tau).
#pragma once

#include <array>

namespace naoloop::physics {

class TorsoAngleFilter {
 public:
  explicit TorsoAngleFilter(double time_constant_s) : time_constant_s_(time_constant_s) {}

  // Starts from the accelerometer's angles alone (the robot at rest).
  void reset(const std::array<double, 3>& accel_m_s2);
  void update(const std::array<double, 3>& gyro_rad_s, const std::array<double, 3>& accel_m_s2, double dt_s);

  double roll_rad() const { return roll_rad_; }
  double pitch_rad() const { return pitch_rad_; }

 private:
  double time_constant_s_;
  double roll_rad_ = 0.0;
  double pitch_rad_ = 0.0;
};

}  // namespace naoloop::physics
