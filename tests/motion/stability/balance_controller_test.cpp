#include "motion/stability/balance_controller.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "motion/stability/torso_p_controller.h"
#include "platform/config/yaml_fields.h"
#include "platform/kinematics/nao_model.h"
#include "platform/util/input_error.h"

namespace naoloop::stability {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

BalanceInput leaning(double pitch_rad, double roll_rad, MotionMode mode, SupportFoot support) {
  BalanceInput in;
  in.dt_s = 0.012;
  in.torso_pitch_rad = pitch_rad;
  in.torso_roll_rad = roll_rad;
  in.gyro_rad_s = {0.3, -0.2, 0.1};
  in.fsr_kg = {1, 1, 1, 1, 0.5, 0.5, 0.5, 0.5};
  in.mode = mode;
  in.support = support;
  in.phase = 0.4;
  return in;
}

// Torso pitch in the sole frame (positive = leaning forward) for a leg pose.
double torso_pitch_over_sole(const kinematics::NaoModel& model, const std::array<double, 6>& leg) {
  const kinematics::Transformd t = model.torso_in_sole(kinematics::Leg::kLeft, leg.data());
  const Eigen::Vector3d x_axis = t.rotation.col(0);
  return std::atan2(-x_axis.z(), x_axis.x());
}

TEST(BalanceControllers, NamesListNoneAndTorsoP) {
  const std::vector<std::string> names = balance_controller_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "none"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "torso_p"), names.end());
  for (const std::string& n : names) EXPECT_EQ(make_balance_controller(n)->name(), n);
}

TEST(BalanceControllers, NoneGivesZeroWhateverTheInput) {
  auto none = make_balance_controller("none");
  for (MotionMode mode : {MotionMode::kStand, MotionMode::kWalk, MotionMode::kKick}) {
    const BalanceAdjustment a = none->update(leaning(0.3, -0.2, mode, SupportFoot::kLeft));
    for (double v : {a.left_ankle_pitch_rad, a.right_ankle_pitch_rad, a.left_ankle_roll_rad,
                     a.right_ankle_roll_rad, a.left_hip_pitch_rad, a.right_hip_pitch_rad, a.left_hip_roll_rad,
                     a.right_hip_roll_rad, a.step_forward_m, a.step_left_m}) {
      EXPECT_EQ(v, 0.0);
    }
  }
}

TEST(BalanceControllers, TorsoPOutputIsGainTimesErrorOnTheSupportAnkle) {
  TorsoPController c({0.5, 0.25, 0.0, 0.0, 0.2});
  BalanceInput in = leaning(0.10, -0.04, MotionMode::kWalk, SupportFoot::kLeft);
  in.reference_pitch_rad = 0.02;
  const BalanceAdjustment a = c.update(in);
  EXPECT_DOUBLE_EQ(a.left_ankle_pitch_rad, 0.5 * 0.08);
  EXPECT_DOUBLE_EQ(a.left_ankle_roll_rad, 0.25 * -0.04);
  EXPECT_EQ(a.right_ankle_pitch_rad, 0.0);  // the swing foot is left alone
  EXPECT_EQ(a.right_ankle_roll_rad, 0.0);
  const BalanceAdjustment r = c.update(leaning(0.10, 0.0, MotionMode::kKick, SupportFoot::kRight));
  EXPECT_DOUBLE_EQ(r.right_ankle_pitch_rad, 0.05);
  EXPECT_EQ(r.left_ankle_pitch_rad, 0.0);
  const BalanceAdjustment s = c.update(leaning(0.10, 0.0, MotionMode::kStand, SupportFoot::kBoth));
  EXPECT_DOUBLE_EQ(s.left_ankle_pitch_rad, 0.05);
  EXPECT_DOUBLE_EQ(s.right_ankle_pitch_rad, 0.05);
  ASSERT_FALSE(a.terms.empty());
  EXPECT_EQ(a.terms[0].name, "pitch_error_rad");
  EXPECT_DOUBLE_EQ(a.terms[0].value, 0.08);
}

TEST(BalanceControllers, TorsoPRateTermsAddTheGyro) {
  TorsoPController c({0.5, 0.25, 0.04, 0.02, 0.2});
  BalanceInput in = leaning(0.10, -0.04, MotionMode::kStand, SupportFoot::kBoth);  // gyro (0.3, -0.2, 0.1)
  const BalanceAdjustment a = c.update(in);
  EXPECT_DOUBLE_EQ(a.left_ankle_pitch_rad, 0.5 * 0.10 + 0.04 * -0.2);
  EXPECT_DOUBLE_EQ(a.right_ankle_roll_rad, 0.25 * -0.04 + 0.02 * 0.3);
}

TEST(BalanceControllers, TorsoPCorrectionIsClamped) {
  TorsoPController c({2.0, 2.0, 0.0, 0.0, 0.1});
  const BalanceAdjustment a = c.update(leaning(0.5, -0.5, MotionMode::kStand, SupportFoot::kBoth));
  EXPECT_DOUBLE_EQ(a.left_ankle_pitch_rad, 0.1);
  EXPECT_DOUBLE_EQ(a.right_ankle_roll_rad, -0.1);
}

TEST(BalanceControllers, TorsoPLeaningForwardPushesTheTorsoBack) {
  // Through the kinematics: with the sole flat on the floor, the ankle pitch offset torso_p gives for a
  // forward lean tilts the torso backwards.
  const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  TorsoPController c({0.3, 0.2, 0.0, 0.0, 0.15});
  const BalanceAdjustment a = c.update(leaning(0.1, 0.0, MotionMode::kStand, SupportFoot::kBoth));
  ASSERT_GT(a.left_ankle_pitch_rad, 0.0);
  std::array<double, 6> leg = {0.0, 0.0, -0.4, 0.8, -0.4, 0.0};
  const double before = torso_pitch_over_sole(model, leg);
  leg[4] += a.left_ankle_pitch_rad;
  const double after = torso_pitch_over_sole(model, leg);
  EXPECT_NEAR(after - before, -a.left_ankle_pitch_rad, 1e-9);
  // And roll: leaning about +x is answered by an ankle roll that rotates the torso about -x.
  const BalanceAdjustment r = c.update(leaning(0.0, 0.1, MotionMode::kStand, SupportFoot::kBoth));
  ASSERT_GT(r.left_ankle_roll_rad, 0.0);
  std::array<double, 6> leg2 = {0.0, 0.0, -0.4, 0.8, -0.4, 0.0};
  const auto roll = [&](const std::array<double, 6>& l) {
    const kinematics::Transformd t = model.torso_in_sole(kinematics::Leg::kLeft, l.data());
    const Eigen::Vector3d y_axis = t.rotation.col(1);
    return std::atan2(y_axis.z(), y_axis.y());
  };
  const double roll_before = roll(leg2);
  leg2[5] += r.left_ankle_roll_rad;
  EXPECT_NEAR(roll(leg2) - roll_before, -r.left_ankle_roll_rad, 1e-9);
}

TEST(BalanceControllers, TorsoPDefaultsAreTheShippedFile) {
  const std::string path = NAOLOOP_SOURCE_DIR "/config/motion/balance.yaml";
  const config::Fields section = config::YamlFile::load(path).root().map("torso_p");
  const TorsoPParameters f = load_torso_p_parameters(section), d;
  EXPECT_EQ(f.pitch_gain, d.pitch_gain);
  EXPECT_EQ(f.roll_gain, d.roll_gain);
  EXPECT_EQ(f.pitch_rate_gain, d.pitch_rate_gain);
  EXPECT_EQ(f.roll_rate_gain, d.roll_rate_gain);
  EXPECT_EQ(f.max_correction_rad, d.max_correction_rad);
}

TEST(BalanceControllers, GainsComeFromTheFile) {
  const std::string path =
      write_file("balance_gains.yaml", "torso_p:\n  pitch_gain: 1.5\n  pitch_rate_gain: 0\n");
  auto c = make_balance_controller("torso_p", path);
  const BalanceAdjustment a = c->update(leaning(0.02, 0.0, MotionMode::kStand, SupportFoot::kBoth));
  EXPECT_DOUBLE_EQ(a.left_ankle_pitch_rad, 1.5 * 0.02);
}

TEST(BalanceControllers, UnknownNameIsAnInputErrorListingTheKnownOnes) {
  try {
    make_balance_controller("pid_of_doom");
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("torso_p"), std::string::npos) << e.what();
  }
}

TEST(BalanceControllers, BadFilesAreInputErrorsNamingTheField) {
  struct Case {
    std::string text, field;
  };
  const std::vector<Case> cases = {
      {"torso_p:\n  pitch_gain: -1\n", "pitch_gain"},
      {"torso_p:\n  pitch_gian: 1\n", "pitch_gian"},
      {"torso_p:\n  roll_gain: .nan\n", "roll_gain"},
      {"torso_p:\n  max_correction_rad: abc\n", "max_correction_rad"},
      {"torso_p:\n  pitch_rate_gain: -0.1\n", "pitch_rate_gain"},
      {"torso_pp:\n  pitch_gain: 1\n", "torso_pp"},
      {"torso_p: [1, 2]\n", "torso_p"},
      {"none:\n  gain: 1\n", "gain"},
      {"torso_p: {pitch_gain: 1\n", ""},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = write_file("balance_bad_" + std::to_string(i) + ".yaml", cases[i].text);
    try {
      make_balance_controller("torso_p", path);
      make_balance_controller("none", path);
      ADD_FAILURE() << "no error for: " << cases[i].text;
    } catch (const util::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(cases[i].field), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(make_balance_controller("torso_p", "/nonexistent/balance.yaml"), util::InputError);
}

}  // namespace
}  // namespace naoloop::stability
