// A robot's pose in the field frame (README.md of this folder) and the maps between the robot
// frame (common/localization/percepts/README.md) and the field frame it defines.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace naoloop::field {

inline constexpr double kPi = 3.14159265358979323846;

// An angle in (-pi, pi].
inline double wrap_angle_rad(double angle_rad) {
  const double a = std::remainder(angle_rad, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

struct FieldPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;  // heading of the robot's x axis, counter-clockwise from the field's +x

  Eigen::Vector2d position_m() const { return {x_m, y_m}; }
  // A point of the robot frame in the field frame.
  Eigen::Vector2d to_field(const Eigen::Vector2d& robot_m) const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    return {x_m + c * robot_m.x() - s * robot_m.y(), y_m + s * robot_m.x() + c * robot_m.y()};
  }
  // A point of the field frame in the robot frame.
  Eigen::Vector2d to_robot(const Eigen::Vector2d& field_m) const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    const Eigen::Vector2d d = field_m - position_m();
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  }
  // This pose moved by `delta`, a motion given in this pose's own robot frame.
  FieldPose moved_by(const FieldPose& delta) const {
    const Eigen::Vector2d p = to_field(delta.position_m());
    return {p.x(), p.y(), wrap_angle_rad(theta_rad + delta.theta_rad)};
  }
  // The motion from this pose to `other`, in this pose's robot frame (the inverse of moved_by).
  FieldPose delta_to(const FieldPose& other) const {
    const Eigen::Vector2d p = to_robot(other.position_m());
    return {p.x(), p.y(), wrap_angle_rad(other.theta_rad - theta_rad)};
  }
  // The pose the field's point symmetry maps this one to (the other half, turned round).
  FieldPose mirrored() const { return {-x_m, -y_m, wrap_angle_rad(theta_rad + kPi)}; }
};

}  // namespace naoloop::field
