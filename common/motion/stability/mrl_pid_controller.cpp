#include "motion/stability/mrl_pid_controller.h"

#include <numeric>

#include "motion/stability/support_ankles.h"
#include "platform/config/yaml_fields.h"
#include "platform/util/input_error.h"

namespace naoloop::stability {

MrlPidParameters load_mrl_pid_parameters(const config::Fields& section) {
  section.allow_only(
      {"yp", "yi", "yd", "xp", "xi", "xd", "min_theta_y_rad", "max_theta_y_rad", "history_length"});
  MrlPidParameters p;
  const config::Range gain = config::Range::closed(-100.0, 100.0);
  p.yp = section.number_or("yp", p.yp, gain);
  p.yi = section.number_or("yi", p.yi, gain);
  p.yd = section.number_or("yd", p.yd, gain);
  p.xp = section.number_or("xp", p.xp, gain);
  p.xi = section.number_or("xi", p.xi, gain);
  p.xd = section.number_or("xd", p.xd, gain);
  p.min_theta_y_rad =
      section.number_or("min_theta_y_rad", p.min_theta_y_rad, config::Range::closed(-1.0, 1.0));
  p.max_theta_y_rad =
      section.number_or("max_theta_y_rad", p.max_theta_y_rad, config::Range::closed(-1.0, 1.0));
  if (p.min_theta_y_rad > p.max_theta_y_rad) {
    throw section.error("min_theta_y_rad", "must not exceed max_theta_y_rad");
  }
  p.history_length = section.integer_or("history_length", p.history_length, 1, 100000);
  return p;
}

void MrlPidController::push(std::deque<double>& history, double& sum, double value) const {
  history.push_front(value);
  while (static_cast<int>(history.size()) > parameters_.history_length) history.pop_back();
  sum = std::accumulate(history.begin(), history.end(), 0.0);  // no drift from running sums
}

BalanceAdjustment MrlPidController::update(const BalanceInput& input) {
  const MrlPidParameters& p = parameters_;
  const double e_y = input.reference_pitch_rad - input.torso_pitch_rad;
  const double edot_y = 0.0 - input.gyro_rad_s[1];
  push(history_y_, sum_y_, crop(e_y, p.min_theta_y_rad, p.max_theta_y_rad));
  const double u_pitch = p.yp * (e_y - kMrlSagittalBandShare * crop(e_y, -kMrlDeadBandRad, kMrlDeadBandRad)) +
                         p.yi * sum_y_ * kMrlHistoryFactor + p.yd * edot_y;

  const double e_x = input.reference_roll_rad - input.torso_roll_rad;
  const double edot_x = 0.0 - input.gyro_rad_s[0];
  push(history_x_, sum_x_, e_x);
  const double u_roll = p.xp * (e_x - kMrlCoronalBandShare * crop(e_x, -kMrlDeadBandRad, kMrlDeadBandRad)) +
                        p.xi * sum_x_ * kMrlHistoryFactor +
                        p.xd * (edot_x + crop(edot_x, -kMrlRateDeadBandRad_S, kMrlRateDeadBandRad_S) * 2);

  BalanceAdjustment out;
  const AnkleSelection ankles = support_ankles(input.mode, input.support);
  if (ankles.left) out.left_ankle_pitch_rad = u_pitch;
  if (ankles.right) out.right_ankle_pitch_rad = u_pitch;
  if (input.mode == MotionMode::kKick) {
    if (ankles.left) out.left_ankle_roll_rad = u_roll;
    if (ankles.right) out.right_ankle_roll_rad = u_roll;
  }
  out.terms = {{"error_y_rad", e_y}, {"history_y_sum_rad", sum_y_}, {"ankle_pitch_rad", u_pitch},
               {"error_x_rad", e_x}, {"history_x_sum_rad", sum_x_}, {"ankle_roll_rad", u_roll}};
  return out;
}

}  // namespace naoloop::stability
