// The joint limits an engine clamps to come from its robot's URDF: on the NAO's they are the
// published table's; a URDF with a narrower knee clamps the knee there.
#include "motion/walk/joint_targets.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "platform/kinematics/nao_model.h"
#include "platform/util/config_dir.h"

namespace naoloop::walk {
namespace {

using robot::Joint;

TEST(JointTargets, TheNaoUrdfsLimitsAreThePublishedOnes) {
  const JointLimitTable limits = joint_limits_of(kinematics::NaoModel::load_default().robot());
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
    const robot::JointLimits table = robot::joint_limits(static_cast<Joint>(j));
    EXPECT_NEAR(limits[j].lower_rad, table.lower_rad, 1e-4) << robot::name(static_cast<Joint>(j));
    EXPECT_NEAR(limits[j].upper_rad, table.upper_rad, 1e-4) << robot::name(static_cast<Joint>(j));
  }
}

TEST(JointTargets, ANarrowerKneeInTheUrdfClampsTheKneeThere) {
  std::ifstream in(util::config_path("robots/nao.urdf"));
  std::stringstream text;
  text << in.rdbuf();
  // LKneePitch's upper limit -> 1.0 rad.
  std::string urdf = text.str();
  const std::size_t upper = urdf.find("upper=\"", urdf.find("<joint name=\"LKneePitch\"")) + 7;
  urdf.replace(upper, urdf.find('"', upper) - upper, "1.0");
  const std::string path = ::testing::TempDir() + "/narrow_knee.urdf";
  { std::ofstream(path) << urdf; }
  const JointLimitTable limits = joint_limits_of(kinematics::NaoModel::load(path).robot());
  EXPECT_DOUBLE_EQ(limits[robot::index(Joint::kLKneePitch)].upper_rad, 1.0);
  WalkOutput out;
  out.position_rad[robot::index(Joint::kLKneePitch)] = 1.5;
  add_balance_and_clamp(out, limits);
  EXPECT_DOUBLE_EQ(out.position_rad[robot::index(Joint::kLKneePitch)], 1.0);
  EXPECT_GE(out.clamped_joints, 1);
}

}  // namespace
}  // namespace naoloop::walk
