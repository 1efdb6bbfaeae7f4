#include "motion/walk/walk_parameters.h"

#include "platform/config/yaml_fields.h"
#include "platform/util/config_dir.h"

namespace naoloop::walk {
namespace {

using config::Range;

void read_kick(const config::Fields& f, KickParameters& k) {
  f.allow_only({"shift_s", "lift_s", "swing_s", "return_s", "lower_s", "unshift_s", "shift_m",
                "lift_height_m", "back_m", "forward_m"});
  const Range phase = Range{0.0, 5.0, true, false};
  k.shift_s = f.number_or("shift_s", k.shift_s, phase);
  k.lift_s = f.number_or("lift_s", k.lift_s, phase);
  k.swing_s = f.number_or("swing_s", k.swing_s, phase);
  k.return_s = f.number_or("return_s", k.return_s, phase);
  k.lower_s = f.number_or("lower_s", k.lower_s, phase);
  k.unshift_s = f.number_or("unshift_s", k.unshift_s, phase);
  k.shift_m = f.number_or("shift_m", k.shift_m, Range::closed(0.0, 0.1));
  k.lift_height_m = f.number_or("lift_height_m", k.lift_height_m, Range::closed(0.0, 0.08));
  k.back_m = f.number_or("back_m", k.back_m, Range::closed(0.0, 0.08));
  k.forward_m = f.number_or("forward_m", k.forward_m, Range::closed(0.0, 0.12));
}

}  // namespace

WalkParameters load_walk_parameters(const std::string& path_in) {
  const std::string path = path_in.empty() ? util::config_path("motion/walk.yaml") : path_in;
  const config::YamlFile file = config::YamlFile::load(path);
  WalkParameters p;
  if (file.empty()) return p;
  const config::Fields f = file.root();
  f.allow_only({"period_s",
                "hip_height_m",
                "step_height_m",
                "foot_forward_m",
                "foot_spread_m",
                "torso_pitch_rad",
                "hip_sway_m",
                "max_forward_mps",
                "max_backward_mps",
                "max_left_mps",
                "max_turn_rad_s",
                "forward_accel_mps2",
                "left_accel_mps2",
                "turn_accel_rad_s2",
                "switch_min_phase",
                "switch_timeout_phase",
                "fsr_min_total_kg",
                "stand_up_s",
                "leg_stiffness",
                "arm_stiffness",
                "head_stiffness",
                "arm_swing_rad_per_m",
                "kick",
                "odometry_scale"});
  p.period_s = f.number_or("period_s", p.period_s, Range::closed(0.1, 1.0));
  p.hip_height_m = f.number_or("hip_height_m", p.hip_height_m, Range::closed(0.15, 0.245));
  p.step_height_m = f.number_or("step_height_m", p.step_height_m, Range::closed(0.0, 0.06));
  p.foot_forward_m = f.number_or("foot_forward_m", p.foot_forward_m, Range::closed(-0.05, 0.05));
  p.foot_spread_m = f.number_or("foot_spread_m", p.foot_spread_m, Range::closed(-0.01, 0.05));
  p.torso_pitch_rad = f.number_or("torso_pitch_rad", p.torso_pitch_rad, Range::closed(-0.3, 0.5));
  p.hip_sway_m = f.number_or("hip_sway_m", p.hip_sway_m, Range::closed(0.0, 0.05));
  p.max_forward_mps = f.number_or("max_forward_mps", p.max_forward_mps, Range::closed(0.0, 0.6));
  p.max_backward_mps = f.number_or("max_backward_mps", p.max_backward_mps, Range::closed(0.0, 0.4));
  p.max_left_mps = f.number_or("max_left_mps", p.max_left_mps, Range::closed(0.0, 0.2));
  p.max_turn_rad_s = f.number_or("max_turn_rad_s", p.max_turn_rad_s, Range::closed(0.0, 2.0));
  p.forward_accel_mps2 = f.number_or("forward_accel_mps2", p.forward_accel_mps2, Range::positive(10.0));
  p.left_accel_mps2 = f.number_or("left_accel_mps2", p.left_accel_mps2, Range::positive(10.0));
  p.turn_accel_rad_s2 = f.number_or("turn_accel_rad_s2", p.turn_accel_rad_s2, Range::positive(20.0));
  p.switch_min_phase = f.number_or("switch_min_phase", p.switch_min_phase, Range::closed(0.0, 1.0));
  p.switch_timeout_phase =
      f.number_or("switch_timeout_phase", p.switch_timeout_phase, Range::closed(1.0, 3.0));
  p.fsr_min_total_kg = f.number_or("fsr_min_total_kg", p.fsr_min_total_kg, Range::closed(0.0, 10.0));
  p.stand_up_s = f.number_or("stand_up_s", p.stand_up_s, Range::closed(0.0, 10.0));
  p.leg_stiffness = f.number_or("leg_stiffness", p.leg_stiffness, Range::closed(0.0, 1.0));
  p.arm_stiffness = f.number_or("arm_stiffness", p.arm_stiffness, Range::closed(0.0, 1.0));
  p.head_stiffness = f.number_or("head_stiffness", p.head_stiffness, Range::closed(0.0, 1.0));
  p.arm_swing_rad_per_m = f.number_or("arm_swing_rad_per_m", p.arm_swing_rad_per_m, Range::closed(0.0, 20.0));
  if (const auto kick = f.optional_map("kick")) read_kick(*kick, p.kick);
  read_odometry_scale(f, p.odometry_scale);
  return p;
}

}  // namespace naoloop::walk
