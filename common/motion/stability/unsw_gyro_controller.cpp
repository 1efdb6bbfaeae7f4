#include "motion/stability/unsw_gyro_controller.h"

#include "motion/stability/support_ankles.h"
#include "platform/config/yaml_fields.h"

namespace naoloop::stability {

UnswGyroParameters load_unsw_gyro_parameters(const config::Fields& section) {
  section.allow_only({"filter_alpha", "divisor"});
  UnswGyroParameters p;
  p.filter_alpha = section.number_or("filter_alpha", p.filter_alpha, config::Range::closed(0.0, 0.999));
  p.divisor = section.number_or("divisor", p.divisor, config::Range::closed(1.0, 1000.0));
  return p;
}

BalanceAdjustment UnswGyroController::update(const BalanceInput& input) {
  const double a = parameters_.filter_alpha;
  filtered_y_ = a * filtered_y_ + (1.0 - a) * input.gyro_rad_s[1];
  filtered_x_ = a * filtered_x_ + (1.0 - a) * input.gyro_rad_s[0];
  const double u_pitch = filtered_y_ / parameters_.divisor;
  const double u_roll = input.mode == MotionMode::kKick ? filtered_x_ / parameters_.divisor : 0.0;

  BalanceAdjustment out;
  const AnkleSelection ankles = support_ankles(input.mode, input.support);
  if (ankles.left) out.left_ankle_pitch_rad = u_pitch;
  if (ankles.right) out.right_ankle_pitch_rad = u_pitch;
  if (input.mode == MotionMode::kKick) {
    if (ankles.left) out.left_ankle_roll_rad = u_roll;
    if (ankles.right) out.right_ankle_roll_rad = u_roll;
  }
  out.terms = {{"filtered_gyro_y_rad_s", filtered_y_},
               {"filtered_gyro_x_rad_s", filtered_x_},
               {"ankle_pitch_rad", u_pitch},
               {"ankle_roll_rad", u_roll}};
  return out;
}

}  // namespace naoloop::stability
