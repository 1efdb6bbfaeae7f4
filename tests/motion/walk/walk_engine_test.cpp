#include "motion/walk/walk_engine.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "motion/stability/torso_p_controller.h"
#include "motion/walk/joint_targets.h"

namespace naoloop::walk {
namespace {

using robot::index;
using robot::Joint;
using stability::MotionMode;
using stability::SupportFoot;

constexpr double kDt = 0.01;

double yaw_of(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

// FSR model of a flat floor: a lifted foot carries nothing; with both feet down, the foot that has
// been the swing foot past mid-step carries a little more (it has just landed).
using FsrModel = std::function<std::array<double, 8>(const WalkOutput&)>;
std::array<double, 8> loads(double left_kg, double right_kg) {
  const double l = left_kg / 4, r = right_kg / 4;
  return {l, l, l, l, r, r, r, r};
}
std::array<double, 8> landing_fsr(const WalkOutput& out) {
  if (out.left_foot_height_m > 1e-4) return loads(0, 5);
  if (out.right_foot_height_m > 1e-4) return loads(5, 0);
  if (out.mode == MotionMode::kWalk && out.phase >= 0.5) {
    return out.support == SupportFoot::kLeft ? loads(2, 3) : loads(3, 2);
  }
  return loads(2.5, 2.5);
}
std::array<double, 8> no_fsr(const WalkOutput&) { return {}; }

// The engine driving a robot whose joints follow the targets exactly.
class Rig {
 public:
  explicit Rig(WalkParameters p = {}, FsrModel fsr = no_fsr)
      : model_(kinematics::NaoModel::load_default()), engine_(model_, p), ik_(model_), fsr_(std::move(fsr)) {
    sensors_.dt_s = kDt;
    sensors_.joint_position_rad = engine_.stand_pose_rad();
  }
  WalkEngine& engine() { return engine_; }
  const LegIk& ik() const { return ik_; }
  WalkOutput cycle(stability::BalanceController* balance = nullptr) {
    const WalkOutput out = engine_.step(sensors_, balance);
    sensors_.joint_position_rad = out.position_rad;
    sensors_.fsr_kg = fsr_(out);
    time_s_ += kDt;
    return out;
  }
  void stand_up() {
    for (int i = 0; i < 101; ++i) cycle();
  }
  std::array<kinematics::Transformd, 2> soles(const WalkOutput& out) const {
    return ik_.soles_in_torso(walk::read_legs(out.position_rad));
  }
  void set_start_pose(const std::array<double, robot::kNumJoints>& q) { sensors_.joint_position_rad = q; }
  void set_lean(double pitch_rad) { sensors_.torso_pitch_rad = pitch_rad; }
  double time_s() const { return time_s_; }

 private:
  kinematics::NaoModel model_;
  WalkEngine engine_;
  LegIk ik_;
  FsrModel fsr_;
  WalkSensors sensors_;
  double time_s_ = 0;
};

WalkRequest walk(double forward, double left = 0, double turn = 0) {
  WalkRequest r;
  r.mode = MotionMode::kWalk;
  r.forward_mps = forward;
  r.left_mps = left;
  r.turn_rad_s = turn;
  return r;
}

TEST(WalkEngine, StandsUpFromTheMeasuredPoseOverTheStandUpTime) {
  Rig rig;
  std::array<double, robot::kNumJoints> start{};  // every joint at 0: legs straight
  start[index(Joint::kLShoulderPitch)] = 0.5;
  rig.set_start_pose(start);
  const auto stand = rig.engine().stand_pose_rad();
  const WalkOutput first = rig.cycle();
  EXPECT_TRUE(first.standing_up);
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
    EXPECT_NEAR(first.position_rad[j], start[j], 0.01 * std::abs(stand[j] - start[j]) + 1e-12) << j;
  }
  for (int i = 1; i < 49; ++i) rig.cycle();
  const WalkOutput half = rig.cycle();  // t = 0.5 s: half way (smooth profile)
  const std::size_t knee = index(Joint::kLKneePitch);
  EXPECT_NEAR(half.position_rad[knee], 0.5 * (start[knee] + stand[knee]), 1e-9);
  for (int i = 0; i < 50; ++i) rig.cycle();
  const WalkOutput done = rig.cycle();
  EXPECT_FALSE(done.standing_up);
  EXPECT_EQ(done.mode, MotionMode::kStand);
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) EXPECT_NEAR(done.position_rad[j], stand[j], 1e-9) << j;
}

TEST(WalkEngine, StandPosePutsTheHipsAtTheHipHeight) {
  Rig rig;
  rig.stand_up();
  const WalkOutput out = rig.cycle();
  const auto soles = rig.soles(out);
  for (const auto& sole : soles) {
    EXPECT_NEAR(sole.translation.z(), -0.085 - 0.23, 1e-6);
    EXPECT_NEAR(sole.translation.x(), 0.0, 1e-6);
  }
  EXPECT_NEAR(soles[0].translation.y(), 0.05, 1e-6);
  EXPECT_NEAR(soles[1].translation.y(), -0.05, 1e-6);
}

TEST(WalkEngine, WalkingInPlaceStepsEveryPeriodAndLiftsTheStepHeight) {
  Rig rig;
  rig.stand_up();
  rig.engine().request(walk(0));
  std::vector<double> switches;
  std::uint64_t steps = 0;
  double peak_lift_fk = 0, peak_lift_cmd = 0;
  SupportFoot last = SupportFoot::kBoth;
  for (int i = 0; i < 400; ++i) {
    const WalkOutput out = rig.cycle();
    ASSERT_EQ(out.mode, MotionMode::kWalk);
    if (out.step_count != steps) {
      steps = out.step_count;
      switches.push_back(rig.time_s());
      EXPECT_NE(out.support, last);
    }
    last = out.support;
    const auto soles = rig.soles(out);
    const double lift = out.support == SupportFoot::kRight
                            ? soles[0].translation.z() - soles[1].translation.z()
                            : soles[1].translation.z() - soles[0].translation.z();
    EXPECT_NEAR(lift, 0.02 * 0.5 * (1 - std::cos(2 * M_PI * out.phase)), 1e-6) << "phase " << out.phase;
    peak_lift_fk = std::max(peak_lift_fk, lift);
    peak_lift_cmd = std::max({peak_lift_cmd, out.left_foot_height_m, out.right_foot_height_m});
    EXPECT_LT(out.ik_residual, 1e-8);
  }
  ASSERT_GE(switches.size(), 10u);
  for (std::size_t i = 1; i < switches.size(); ++i) EXPECT_NEAR(switches[i] - switches[i - 1], 0.25, kDt / 2);
  // Sampled every 0.04 of phase: the peak sample is at phase 0.48.
  EXPECT_NEAR(peak_lift_cmd, 0.02 * 0.5 * (1 - std::cos(2 * M_PI * 0.48)), 1e-9);
  EXPECT_NEAR(peak_lift_fk, peak_lift_cmd, 1e-6);  // the forward kinematics of the targets lift the sole
}

TEST(WalkEngine, ForwardProgressPerStepMatchesTheCommandedSpeed) {
  for (double v : {0.1, 0.2, 0.3}) {
    Rig rig;
    rig.stand_up();
    rig.engine().request(walk(v));
    // Per step the support sole moves back under the torso by v T (linearly in the phase).
    std::vector<double> progress;
    double first_x = 0, first_phase = 0, last_x = 0, last_phase = 0;
    std::uint64_t steps = 0;
    for (int i = 0; i < 500; ++i) {
      const WalkOutput out = rig.cycle();
      const auto soles = rig.soles(out);
      const double x = soles[out.support == SupportFoot::kLeft ? 0 : 1].translation.x();
      if (out.step_count != steps) {
        if (steps > 0 && last_phase > first_phase)
          progress.push_back((first_x - last_x) / (last_phase - first_phase));
        steps = out.step_count;
        first_x = x;
        first_phase = out.phase;
      }
      last_x = x;
      last_phase = out.phase;
    }
    ASSERT_GT(progress.size(), 10u);
    EXPECT_NEAR(progress.back(), v * 0.25, 1e-5) << "speed " << v;
  }
}

TEST(WalkEngine, SpeedChangesRespectTheAccelerationLimit) {
  WalkParameters p;
  p.forward_accel_mps2 = 0.4;
  Rig rig(p);
  rig.stand_up();
  rig.engine().request(walk(0.3));
  std::vector<double> per_step;
  std::uint64_t steps = 0;
  for (int i = 0; i < 600; ++i) {
    if (i == 400) rig.engine().request(walk(-0.1));
    const WalkOutput out = rig.cycle();
    if (per_step.empty() || out.step_count != steps) {
      per_step.push_back(out.forward_mps);
      steps = out.step_count;
    }
  }
  const double max_change = 0.4 * 0.25;
  EXPECT_LE(per_step.front(), max_change + 1e-12);
  bool reached = false;
  for (std::size_t i = 1; i < per_step.size(); ++i) {
    EXPECT_LE(std::abs(per_step[i] - per_step[i - 1]), max_change + 1e-12) << "step " << i;
    reached = reached || std::abs(per_step[i] - 0.3) < 1e-12;
  }
  EXPECT_TRUE(reached);
  EXPECT_NEAR(per_step.back(), -0.1, 1e-12);
}

TEST(WalkEngine, RequestsAreClampedToTheMaxSpeeds) {
  Rig rig;
  rig.stand_up();
  rig.engine().request(walk(2.0, -1.0, 5.0));
  WalkOutput out;
  for (int i = 0; i < 500; ++i) out = rig.cycle();
  EXPECT_DOUBLE_EQ(out.forward_mps, 0.3);
  EXPECT_DOUBLE_EQ(out.left_mps, -0.1);
  EXPECT_DOUBLE_EQ(out.turn_rad_s, 0.8);
}

TEST(WalkEngine, JointTargetsStayWithinTheJointLimitsAtEveryMaxSpeed) {
  for (const WalkRequest& r : {walk(0.3), walk(-0.15), walk(0, 0.1), walk(0, -0.1), walk(0, 0, 0.8),
                               walk(0, 0, -0.8), walk(0.3, 0.1, 0.8), walk(-0.15, -0.1, -0.8)}) {
    Rig rig;
    rig.stand_up();
    rig.engine().request(r);
    for (int i = 0; i < 400; ++i) {
      const WalkOutput out = rig.cycle();
      ASSERT_EQ(out.clamped_joints, 0) << r.forward_mps << " " << r.left_mps << " " << r.turn_rad_s;
      ASSERT_LT(out.ik_residual, 1e-8);
      const auto soles = rig.soles(out);
      // The feet never come closer than in the stand (no crossing).
      ASSERT_GT(soles[0].translation.y() - soles[1].translation.y(), 0.1 - 1e-6);
    }
  }
}

TEST(WalkEngine, TurningYawsTheSolesOppositeWaysWithTheOneHipYawPitch) {
  Rig rig;
  rig.stand_up();
  rig.engine().request(walk(0, 0, 0.6));
  double max_relative = 0;
  for (int i = 0; i < 400; ++i) {
    const WalkOutput out = rig.cycle();
    const auto soles = rig.soles(out);
    const double yl = yaw_of(soles[0].rotation), yr = yaw_of(soles[1].rotation);
    EXPECT_NEAR(out.feet.left.yaw_rad, -out.feet.right.yaw_rad, 1e-12);
    EXPECT_NEAR(yl - yr, out.feet.left.yaw_rad - out.feet.right.yaw_rad, 1e-6);
    EXPECT_NEAR(yl + yr, 0.0, 0.02);  // the mean yaw the one HipYawPitch gives up
    max_relative = std::max(max_relative, yl - yr);
  }
  EXPECT_NEAR(max_relative, 2 * 0.6 * 0.25, 1e-6);
}

TEST(WalkEngine, SupportSwitchesWhenTheSwingFootTakesTheLoad) {
  Rig rig(WalkParameters{}, landing_fsr);
  rig.stand_up();
  rig.engine().request(walk(0.1));
  std::vector<double> switches;
  std::uint64_t steps = 0;
  for (int i = 0; i < 400; ++i) {
    const WalkOutput out = rig.cycle();
    if (out.step_count != steps) {
      steps = out.step_count;
      switches.push_back(rig.time_s());
    }
  }
  ASSERT_GE(switches.size(), 10u);
  // The swing foot lands at phase 1; its load is read the next cycle.
  for (std::size_t i = 1; i < switches.size(); ++i)
    EXPECT_NEAR(switches[i] - switches[i - 1], 0.25 + kDt, kDt / 2);
}

TEST(WalkEngine, AnEarlyLandingEndsTheStepButNotBeforeHalfThePeriod) {
  // The swing foot reads heavier from phase 0.3 on: the step ends as soon as phase 0.5 is passed.
  const FsrModel early = [](const WalkOutput& out) {
    if (out.mode != MotionMode::kWalk || out.phase < 0.3) return loads(2.5, 2.5);
    return out.support == SupportFoot::kLeft ? loads(2, 3) : loads(3, 2);
  };
  Rig rig(WalkParameters{}, early);
  rig.stand_up();
  rig.engine().request(walk(0));
  std::vector<double> switches;
  std::uint64_t steps = 0;
  for (int i = 0; i < 300; ++i) {
    const WalkOutput out = rig.cycle();
    if (out.step_count != steps) {
      steps = out.step_count;
      switches.push_back(rig.time_s());
    }
  }
  ASSERT_GE(switches.size(), 5u);
  for (std::size_t i = 1; i < switches.size(); ++i)
    EXPECT_NEAR(switches[i] - switches[i - 1], 0.13, kDt / 2 + 1e-9);
}

TEST(WalkEngine, StepEndsAtTheTimeoutWhenTheSwingFootNeverTakesTheLoad) {
  const FsrModel support_only = [](const WalkOutput& out) {
    return out.support == SupportFoot::kLeft ? loads(5, 0) : loads(0, 5);
  };
  Rig rig(WalkParameters{}, support_only);
  rig.stand_up();
  rig.engine().request(walk(0));
  std::vector<double> switches;
  std::uint64_t steps = 0;
  for (int i = 0; i < 400; ++i) {
    const WalkOutput out = rig.cycle();
    if (out.step_count != steps) {
      steps = out.step_count;
      switches.push_back(rig.time_s());
    }
  }
  ASSERT_GE(switches.size(), 5u);
  for (std::size_t i = 1; i < switches.size(); ++i)
    EXPECT_NEAR(switches[i] - switches[i - 1], 1.3 * 0.25, kDt);
}

TEST(WalkEngine, StandRequestBringsTheRobotBackToTheStand) {
  Rig rig;
  rig.stand_up();
  rig.engine().request(walk(0.3, 0.05, 0.3));
  for (int i = 0; i < 300; ++i) rig.cycle();
  WalkRequest stand;
  rig.engine().request(stand);
  WalkOutput out;
  int walking_cycles = 0;
  for (int i = 0; i < 400; ++i) {
    out = rig.cycle();
    if (out.mode == MotionMode::kWalk) ++walking_cycles;
  }
  EXPECT_EQ(out.mode, MotionMode::kStand);
  EXPECT_LT(walking_cycles, 300);  // decelerates at the limit, then stops
  const auto stand_pose = rig.engine().stand_pose_rad();
  for (std::size_t j = 0; j < robot::kNumJoints; ++j)
    EXPECT_NEAR(out.position_rad[j], stand_pose[j], 1e-7) << j;
}

TEST(WalkEngine, KickLiftsSwingsAndReturnsTheChosenFoot) {
  for (bool kick_left : {true, false}) {
    WalkParameters p;
    Rig rig(p);
    rig.stand_up();
    WalkRequest r;
    r.mode = MotionMode::kKick;
    r.kick_foot = kick_left ? WalkRequest::KickFoot::kLeft : WalkRequest::KickFoot::kRight;
    rig.engine().request(r);
    const int k = kick_left ? 0 : 1, s = kick_left ? 1 : 0;
    double max_lift = 0, max_forward = 0, min_forward = 0, max_shift = 0;
    int kick_cycles = 0;
    WalkOutput out;
    for (int i = 0; i < 400; ++i) {
      out = rig.cycle();
      if (out.mode != MotionMode::kKick) continue;
      ++kick_cycles;
      EXPECT_EQ(out.support, kick_left ? SupportFoot::kRight : SupportFoot::kLeft);
      const auto soles = rig.soles(out);
      max_lift = std::max(max_lift, soles[k].translation.z() - soles[s].translation.z());
      const double ahead = soles[k].translation.x() - soles[s].translation.x();
      max_forward = std::max(max_forward, ahead);
      min_forward = std::min(min_forward, ahead);
      // The torso moves over the support foot: that sole comes under the hip centre.
      const double support_side = kick_left ? -1.0 : 1.0;
      max_shift = std::max(max_shift, 0.05 - support_side * soles[s].translation.y());
      EXPECT_EQ(out.clamped_joints, 0);
      EXPECT_LT(out.ik_residual, 1e-8);
    }
    EXPECT_NEAR(kick_cycles * kDt, p.kick.total_s(), 2 * kDt);
    EXPECT_NEAR(max_lift, p.kick.lift_height_m, 1e-6);
    EXPECT_NEAR(max_forward, p.kick.forward_m, 1e-6);
    EXPECT_NEAR(min_forward, -p.kick.back_m, 1e-6);
    EXPECT_NEAR(max_shift, p.kick.shift_m, 1e-6);
    EXPECT_EQ(out.mode, MotionMode::kStand);
    const auto stand_pose = rig.engine().stand_pose_rad();
    for (std::size_t j = 0; j < robot::kNumJoints; ++j) EXPECT_NEAR(out.position_rad[j], stand_pose[j], 1e-7);
  }
}

TEST(WalkEngine, BalanceOffsetsAreAddedToTheSupportAnkle) {
  Rig rig;
  rig.stand_up();
  rig.engine().request(walk(0.1));
  for (int i = 0; i < 60; ++i) rig.cycle();
  stability::TorsoPController torso_p({0.5, 0.0, 0.3});
  rig.set_lean(0.1);
  const WalkOutput with = rig.cycle(&torso_p);
  ASSERT_EQ(with.mode, MotionMode::kWalk);
  const std::size_t ankle =
      index(with.support == SupportFoot::kLeft ? Joint::kLAnklePitch : Joint::kRAnklePitch);
  EXPECT_DOUBLE_EQ(with.balance.terms[2].value, 0.05);
  // The same cycle without the controller: a second engine in the same state.
  Rig twin;
  twin.stand_up();
  twin.engine().request(walk(0.1));
  for (int i = 0; i < 60; ++i) twin.cycle();
  const WalkOutput without = twin.cycle();
  EXPECT_NEAR(with.position_rad[ankle] - without.position_rad[ankle], 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(with.reference_pitch_rad, 0.0);
}

}  // namespace
}  // namespace naoloop::walk
