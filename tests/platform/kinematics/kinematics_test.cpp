// Robot model from URDF, forward kinematics on double and on ceres::Jet, stance IK.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "calibration/core/test_support.h"
#include "platform/kinematics/nao_model.h"
#include "platform/kinematics/stance_ik.h"
#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"

namespace naoloop::kinematics {
namespace {

using calibration::testing::public_urdf_path;

double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

std::map<std::string, double> random_configuration(const RobotModel& model, std::mt19937& rng) {
  std::map<std::string, double> q;
  for (const std::string& name : model.movable_joints()) {
    const JointInfo& j = model.joint(name);
    if (j.mimic) continue;
    const double lo = j.has_limits ? j.lower : -M_PI, hi = j.has_limits ? j.upper : M_PI;
    q[name] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

TEST(Kinematics, ProjectModelAgreesWithPublicUrdf) {
  if (!std::filesystem::exists(public_urdf_path())) GTEST_SKIP() << "no " << public_urdf_path();
  const RobotModel mine = RobotModel::from_urdf_file(util::config_path("robots/nao.urdf"));
  const RobotModel reference = RobotModel::from_urdf_file(public_urdf_path());
  const std::vector<std::pair<std::string, std::string>> chains = {{"l_sole", "torso"},
                                                                   {"torso", "r_sole"},
                                                                   {"l_sole", "r_sole"},
                                                                   {"torso", "CameraTop_optical_frame"},
                                                                   {"torso", "CameraBottom_optical_frame"},
                                                                   {"l_sole", "CameraBottom_optical_frame"},
                                                                   {"r_sole", "CameraTop_optical_frame"},
                                                                   {"Head", "CameraTop_frame"},
                                                                   {"torso", "l_gripper"},
                                                                   {"torso", "r_gripper"},
                                                                   {"torso", "ImuTorsoAccelerometer_frame"}};
  std::mt19937 rng(42);
  double worst_m = 0, worst_rad = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto q = random_configuration(mine, rng);
    for (const auto& [from, to] : chains) {
      const Transformd a = mine.transform(from, to, q);
      const Transformd b = reference.transform(from, to, q);
      worst_m = std::max(worst_m, (a.translation - b.translation).norm());
      worst_rad = std::max(worst_rad, rotation_error(a.rotation, b.rotation));
    }
  }
  EXPECT_LT(worst_m, 1e-9);
  EXPECT_LT(worst_rad, 1e-9);
}

TEST(Kinematics, NaoModelChainsAgreeWithPublicUrdf) {
  if (!std::filesystem::exists(public_urdf_path())) GTEST_SKIP() << "no " << public_urdf_path();
  const NaoModel mine = NaoModel::load_default();
  const RobotModel reference = RobotModel::from_urdf_file(public_urdf_path());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, 6> left, right;
    std::array<double, 2> head = {u(rng), u(rng)};
    for (int i = 0; i < 6; ++i) left[i] = u(rng);
    right = left;
    for (int i = 1; i < 6; ++i) right[i] = u(rng);  // RHipYawPitch = LHipYawPitch (one motor)
    std::map<std::string, double> q;
    for (int i = 0; i < 6; ++i) q[kLeftLegJointNames[i]] = left[i];
    for (int i = 1; i < 6; ++i) q[kRightLegJointNames[i]] = right[i];
    q["HeadYaw"] = head[0];
    q["HeadPitch"] = head[1];
    const Transformd a =
        mine.torso_in_sole(Leg::kLeft, left.data()) *
        mine.optical_in_torso(CameraId::kBottom, head.data(), static_cast<const double*>(nullptr));
    const Transformd b = reference.transform("l_sole", "CameraBottom_optical_frame", q);
    EXPECT_LT((a.translation - b.translation).norm(), 1e-9);
    EXPECT_LT(rotation_error(a.rotation, b.rotation), 1e-9);
    const Transformd c = mine.sole_in_torso(Leg::kRight, right.data());
    const Transformd d = reference.transform("torso", "r_sole", q);
    EXPECT_LT((c.translation - d.translation).norm(), 1e-9);
    EXPECT_LT(rotation_error(c.rotation, d.rotation), 1e-9);
  }
}

TEST(Kinematics, PublishedDimensionsAtZero) {
  const RobotModel model = RobotModel::from_urdf_file(util::config_path("robots/nao.urdf"));
  const std::map<std::string, double> zero;
  // Sole below the hip: HipOffsetZ 85 + thigh 100 + tibia 102.9 + sole 45.11 mm.
  const Transformd sole = model.transform("torso", "l_sole", zero);
  EXPECT_NEAR(sole.translation.x(), 0.0, 1e-12);
  EXPECT_NEAR(sole.translation.y(), 0.050, 1e-12);
  EXPECT_NEAR(sole.translation.z(), -(0.085 + 0.100 + 0.1029 + 0.04511), 1e-12);
  // Bottom camera: neck 126.5 mm, camera x 50.71, z 17.74 mm, pitched 39.7 deg; optical z forward-down.
  const Transformd cam = model.transform("torso", "CameraBottom_optical_frame", zero);
  EXPECT_NEAR(cam.translation.x(), 0.05071, 1e-12);
  EXPECT_NEAR(cam.translation.z(), 0.1265 + 0.01774, 1e-12);
  const Eigen::Vector3d optical_z = cam.rotation.col(2);
  EXPECT_NEAR(std::atan2(-optical_z.z(), optical_z.x()), 0.692896, 1e-9);
  EXPECT_NEAR(cam.rotation.col(0).y(), -1.0, 1e-12);  // optical x points right (-y of the torso)
  // Knee at 90 deg: the ankle swings back by the tibia length.
  const Transformd bent = model.transform("LThigh", "l_ankle", {{"LKneePitch", M_PI / 2}});
  EXPECT_NEAR(bent.translation.x(), -0.1029, 1e-12);
  EXPECT_NEAR(bent.translation.z(), -0.100, 1e-12);
}

TEST(Kinematics, ChainsWalkUpAndDown) {
  const RobotModel model = RobotModel::from_urdf_file(util::config_path("robots/nao.urdf"));
  std::mt19937 rng(5);
  const auto q = random_configuration(model, rng);
  const Transformd a = model.transform("l_sole", "r_sole", q);
  const Transformd b = model.transform("l_sole", "torso", q) * model.transform("torso", "r_sole", q);
  const Transformd back = model.transform("r_sole", "l_sole", q);
  EXPECT_LT((a.translation - b.translation).norm(), 1e-14);
  EXPECT_LT(((a * back).translation).norm(), 1e-14);
  EXPECT_LT(rotation_error((a * back).rotation, Eigen::Matrix3d::Identity()), 1e-14);
}

TEST(Kinematics, JetDerivativesMatchFiniteDifferences) {
  const NaoModel model = NaoModel::load_default();
  using Jet = ceres::Jet<double, 6>;
  std::array<double, 6> q = {0.1, -0.2, -0.4, 0.9, -0.5, 0.05};
  std::array<Jet, 6> qj;
  for (int i = 0; i < 6; ++i) qj[i] = Jet(q[i], i);
  const Transform<Jet> t = model.torso_in_sole(Leg::kLeft, qj.data());
  for (int i = 0; i < 6; ++i) {
    auto plus = q, minus = q;
    plus[i] += 1e-6;
    minus[i] -= 1e-6;
    const Eigen::Vector3d d = (model.torso_in_sole(Leg::kLeft, plus.data()).translation -
                               model.torso_in_sole(Leg::kLeft, minus.data()).translation) /
                              2e-6;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.translation(k).v[i], d(k), 1e-8);
    EXPECT_NEAR(t.translation(0).a, model.torso_in_sole(Leg::kLeft, q.data()).translation(0), 1e-15);
  }
}

TEST(Kinematics, MimicJointFollowsItsMaster) {
  const RobotModel model = RobotModel::from_urdf_file(util::config_path("robots/nao.urdf"));
  const Transformd a = model.transform("torso", "r_sole", {{"LHipYawPitch", -0.3}});
  const Transformd b = model.transform("torso", "r_sole", {});
  EXPECT_GT((a.translation - b.translation).norm(), 1e-3);  // the right leg moved with LHipYawPitch
  try {
    model.transform("torso", "r_sole", {{"RHipYawPitch", 0.1}});
    FAIL() << "a mimic joint's value was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LHipYawPitch"), std::string::npos) << e.what();
  }
}

TEST(Kinematics, BadInputIsNamed) {
  const RobotModel model = RobotModel::from_urdf_file(util::config_path("robots/nao.urdf"));
  try {
    model.chain("torso", "l_foot_nonexistent");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("l_foot_nonexistent"), std::string::npos);
  }
  EXPECT_THROW(model.transform("torso", "l_sole", {{"NoSuchJoint", 0.0}}), std::invalid_argument);
  EXPECT_THROW(RobotModel::from_urdf_string("<robot name='x'><link name='a'/><joint"), std::invalid_argument);
  EXPECT_THROW(RobotModel::from_urdf_file("/nonexistent/robot.urdf"), std::invalid_argument);
}

// The joints must form a tree; each way of breaking it is refused with the joint named.
TEST(Kinematics, JointsThatDoNotFormATreeAreRefusedNamingTheJoint) {
  const auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name='" + name + "' type='fixed'><parent link='" + parent + "'/><child link='" + child +
           "'/></joint>";
  };
  const std::string links = "<link name='a'/><link name='b'/><link name='c'/>";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {joint("j1", "a", "b") + joint("j2", "b", "b"), "joint 'j2'"},                          // own parent
      {joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "c", "a"), "loop"},        // a-b-c-a
      {joint("j1", "a", "b") + joint("j2", "a", "c") + joint("j3", "b", "c"), "joint 'j3'"},  // two parents
  };
  for (const auto& [joints, expected] : cases) {
    try {
      RobotModel::from_urdf_string("<robot name='x'>" + links + joints + "</robot>", "bad.urdf");
      ADD_FAILURE() << joints;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("bad.urdf"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(RobotModel::from_urdf_string(
      "<robot name='x'>" + links + joint("j1", "a", "b") + joint("j2", "b", "c") + "</robot>", "good.urdf"));
}

// The fuzzer's input that made TinyXML read past the end of the text (config/xml_text.h): refused,
// naming the file and the byte, before urdfdom or the joint-tree check parse it.
TEST(Kinematics, AUrdfEndingInsideAUtf8SequenceIsRefusedBeforeAnyXmlParserSeesIt) {
  std::ifstream in(
      std::string(NAOLOOP_SOURCE_DIR) + "/tests/fuzz/corpus/fuzz_urdf/truncated-utf8-lead-byte.urdf",
      std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_EQ(text.str().size(), 2638u);
  try {
    RobotModel::from_urdf_string(text.str(), "cut.urdf");
    ADD_FAILURE() << "accepted";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.urdf: not UTF-8 at byte 2637"), std::string::npos) << e.what();
  }
}

TEST(StanceIk, BothFeetLandInTheTemplate) {
  const NaoModel model = NaoModel::load_default();
  const FeetPlacement feet;
  StancePose pose;
  pose.torso_roll_rad = 0.2;
  pose.torso_pitch_rad = 0.4;
  pose.hip_height_m = 0.2;
  pose.head_pitch_rad = -0.2;
  for (double delta : {0.0, 0.02}) {
    const StanceSolution s = solve_stance(model, feet, pose, delta);
    EXPECT_TRUE(s.within_limits());
    EXPECT_NEAR(s.right_leg_rad[0] - s.left_leg_rad[0], delta, 1e-15);
    const Transformd torso = feet.left_sole_in_feet * model.torso_in_sole(Leg::kLeft, s.left_leg_rad.data());
    const Transformd rsole = torso * model.sole_in_torso(Leg::kRight, s.right_leg_rad.data());
    EXPECT_LT((rsole.translation - feet.right_sole_in_feet.translation).norm(), 1e-10);
    EXPECT_LT(rotation_error(rsole.rotation, Eigen::Matrix3d::Identity()), 1e-10);
    const Eigen::Vector3d rpy = rpy_from_rotation(torso.rotation);  // roll, pitch exact; yaw adjusted
    EXPECT_NEAR(rpy.x(), 0.2, 1e-10);
    EXPECT_NEAR(rpy.y(), 0.4, 1e-10);
    EXPECT_LT(std::abs(rpy.z()), 0.02);
    EXPECT_NEAR((torso * Eigen::Vector3d(0, 0, -0.085)).z(), 0.2, 1e-10);
  }
}

TEST(StanceIk, LimitsAndReach) {
  const NaoModel model = NaoModel::load_default();
  StancePose rolled;
  rolled.torso_roll_rad = 0.6;  // 34 deg: the hip rolls run out
  const StanceSolution s = solve_stance(model, FeetPlacement{}, rolled);
  EXPECT_FALSE(s.within_limits());
  StancePose tall;
  tall.hip_height_m = 0.40;  // higher than the legs are long
  EXPECT_THROW(solve_stance(model, FeetPlacement{}, tall), std::runtime_error);
}

}  // namespace
}  // namespace naoloop::kinematics
