#include "physics/servo_model.h"

#include <algorithm>

namespace naoloop::physics {

void ServoModel::reset(double position_rad) {
  command_rad_ = position_rad;
  setpoint_rad_ = position_rad;
  stiffness_ = 1.0;
  torque_nm_ = 0.0;
}

void ServoModel::set_command(double position_rad, double stiffness) {
  command_rad_ = position_rad;
  stiffness_ = std::clamp(stiffness, 0.0, 1.0);
}

double ServoModel::step(double q_rad, double qdot_rad_s, double dt_s) {
  const double v_max = parameters_.speed_limit_rad_s;
  const double max_move = v_max * dt_s;
  setpoint_rad_ += std::clamp(command_rad_ - setpoint_rad_, -max_move, max_move);

  const double s = stiffness_;
  double tau = s * (parameters_.kp_nm_per_rad * (setpoint_rad_ - q_rad) -
                    parameters_.damping_nm_s_per_rad * qdot_rad_s);

  // Torque-speed line of the motor: full torque at rest, none at the no-load speed.
  const double speed_along = tau >= 0.0 ? qdot_rad_s : -qdot_rad_s;
  const double available = s * parameters_.torque_limit_nm * std::clamp(1.0 - speed_along / v_max, 0.0, 1.0);
  tau = std::clamp(tau, -available, available);
  torque_nm_ = tau;
  return tau;
}

}  // namespace naoloop::physics
