#include "motion/walk/walk_parameters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "platform/util/input_error.h"

namespace naoloop::walk {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(WalkParameters, ShippedFileLoads) {
  const WalkParameters p = load_walk_parameters();
  EXPECT_GT(p.period_s, 0.2);
  EXPECT_LT(p.period_s, 0.3);
  EXPECT_GT(p.hip_height_m, 0.2);
}

TEST(WalkParameters, CodeDefaultsAreTheShippedFile) {
  const WalkParameters f = load_walk_parameters(), d;
  const std::vector<std::pair<double, double>> pairs = {
      {f.period_s, d.period_s},
      {f.hip_height_m, d.hip_height_m},
      {f.step_height_m, d.step_height_m},
      {f.foot_forward_m, d.foot_forward_m},
      {f.foot_spread_m, d.foot_spread_m},
      {f.torso_pitch_rad, d.torso_pitch_rad},
      {f.hip_sway_m, d.hip_sway_m},
      {f.max_forward_mps, d.max_forward_mps},
      {f.max_backward_mps, d.max_backward_mps},
      {f.max_left_mps, d.max_left_mps},
      {f.max_turn_rad_s, d.max_turn_rad_s},
      {f.forward_accel_mps2, d.forward_accel_mps2},
      {f.left_accel_mps2, d.left_accel_mps2},
      {f.turn_accel_rad_s2, d.turn_accel_rad_s2},
      {f.switch_min_phase, d.switch_min_phase},
      {f.switch_timeout_phase, d.switch_timeout_phase},
      {f.fsr_min_total_kg, d.fsr_min_total_kg},
      {f.stand_up_s, d.stand_up_s},
      {f.leg_stiffness, d.leg_stiffness},
      {f.arm_stiffness, d.arm_stiffness},
      {f.head_stiffness, d.head_stiffness},
      {f.arm_swing_rad_per_m, d.arm_swing_rad_per_m},
      {f.kick.shift_s, d.kick.shift_s},
      {f.kick.lift_s, d.kick.lift_s},
      {f.kick.swing_s, d.kick.swing_s},
      {f.kick.return_s, d.kick.return_s},
      {f.kick.lower_s, d.kick.lower_s},
      {f.kick.unshift_s, d.kick.unshift_s},
      {f.kick.shift_m, d.kick.shift_m},
      {f.kick.lift_height_m, d.kick.lift_height_m},
      {f.kick.back_m, d.kick.back_m},
      {f.kick.forward_m, d.kick.forward_m},
  };
  for (std::size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(pairs[i].first, pairs[i].second) << "field " << i;
}

TEST(WalkParameters, ValuesComeFromTheFile) {
  const WalkParameters p =
      load_walk_parameters(write_file("walk_ok.yaml", "period_s: 0.3\nkick:\n  forward_m: 0.1\n"));
  EXPECT_DOUBLE_EQ(p.period_s, 0.3);
  EXPECT_DOUBLE_EQ(p.kick.forward_m, 0.1);
  EXPECT_DOUBLE_EQ(p.hip_height_m, WalkParameters{}.hip_height_m);
}

TEST(WalkParameters, BadFilesAreInputErrorsNamingTheField) {
  struct Case {
    std::string text, field;
  };
  const std::vector<Case> cases = {
      {"period_s: 0\n", "period_s"},
      {"period_s: -0.25\n", "period_s"},
      {"hip_height_m: 0.5\n", "hip_height_m"},
      {"step_height_m: .inf\n", "step_height_m"},
      {"max_forward_mps: fast\n", "max_forward_mps"},
      {"forward_accel_mps2: 0\n", "forward_accel_mps2"},
      {"stepheight_m: 0.02\n", "stepheight_m"},
      {"kick:\n  swing_s: 0\n", "kick.swing_s"},
      {"kick:\n  kick_power: 3\n", "kick_power"},
      {"switch_timeout_phase: 0.5\n", "switch_timeout_phase"},
      {"period_s: [0.25\n", ""},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = write_file("walk_bad_" + std::to_string(i) + ".yaml", cases[i].text);
    try {
      load_walk_parameters(path);
      ADD_FAILURE() << "no error for: " << cases[i].text;
    } catch (const util::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(cases[i].field), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_walk_parameters("/nonexistent/walk.yaml"), util::InputError);
}

}  // namespace
}  // namespace naoloop::walk
