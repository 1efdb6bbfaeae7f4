// The generated model against the project's files: mass, centre of mass, joint limits, bad input.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "motion/physics/link_masses.h"
#include "physics_test_support.h"
#include "platform/kinematics/robot_model.h"
#include "platform/util/input_error.h"

namespace naoloop::physics {
namespace {

using testing::source_path;
using testing::test_config;

// The masses file read with plain yaml-cpp (not the library's loader): link -> (mass, com).
std::map<std::string, std::pair<double, Eigen::Vector3d>> masses_from_yaml() {
  const YAML::Node root = YAML::LoadFile(source_path("config/robots/nao_masses.yaml"));
  std::map<std::string, std::pair<double, Eigen::Vector3d>> out;
  for (const auto& entry : root["links"]) {
    const YAML::Node com = entry.second["com_m"];
    out[entry.first.as<std::string>()] = {
        entry.second["mass_kg"].as<double>(),
        Eigen::Vector3d(com[0].as<double>(), com[1].as<double>(), com[2].as<double>())};
  }
  return out;
}

std::map<std::string, double> joint_values(const JointArray& q) {
  std::map<std::string, double> values;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) values[std::string(robot::kJointNames[i])] = q[i];
  return values;
}

// Centre of mass in the torso frame from the YAML and the project's kinematics.
Eigen::Vector3d com_in_torso(const kinematics::RobotModel& model, const JointArray& q) {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (const auto& [link, mass_com] : masses_from_yaml()) {
    const kinematics::Transformd T = model.transform("torso", link, joint_values(q));
    weighted += mass_com.first * (T * mass_com.second);
    total += mass_com.first;
  }
  return weighted / total;
}

TEST(PhysicsModel, TotalMassIsANaosAndTheMassesFilesSum) {
  PhysicsRobot robot(test_config());
  double sum = 0.0;
  for (const auto& [link, mass_com] : masses_from_yaml()) sum += mass_com.first;
  EXPECT_GT(robot.total_mass_kg(), 5.2);
  EXPECT_LT(robot.total_mass_kg(), 5.6);
  EXPECT_NEAR(robot.total_mass_kg(), sum, 1e-9);
}

TEST(PhysicsModel, CentreOfMassStandingMatchesTheKinematicsAndTheMassesFile) {
  PhysicsRobot robot(test_config());
  const kinematics::RobotModel model =
      kinematics::RobotModel::from_urdf_file(source_path("config/robots/nao.urdf"));
  // Exactly where the project's kinematics put it, for the joint angles the simulation holds.
  const GroundTruth truth = robot.ground_truth();
  const Eigen::Vector3d predicted =
      truth.torso_in_world * com_in_torso(model, robot.true_joint_positions_rad());
  EXPECT_LT((predicted - truth.com_in_world).norm(), 1e-6);
  // And at the nominal standing pose, above the sole (the servos sag a little under the weight).
  const JointArray q = robot::standing_pose_rad();
  const kinematics::Transformd T_sole_torso = model.transform("l_sole", "torso", joint_values(q));
  const double nominal_height_m = (T_sole_torso * com_in_torso(model, q)).z();
  const double simulated_height_m =
      truth.com_in_world.z() - 0.5 * (truth.left_sole_height_m + truth.right_sole_height_m);
  EXPECT_NEAR(simulated_height_m, nominal_height_m, 0.004);
  EXPECT_GT(nominal_height_m, 0.2);
  EXPECT_LT(nominal_height_m, 0.32);
  std::cout << "CoM height standing: nominal " << nominal_height_m << " m, simulated " << simulated_height_m
            << " m\n";
}

TEST(PhysicsModel, JointLimitsAreTheUrdfs) {
  PhysicsRobot robot(test_config());
  const kinematics::RobotModel model =
      kinematics::RobotModel::from_urdf_file(source_path("config/robots/nao.urdf"));
  int checked = 0;
  for (const std::string& name : model.movable_joints()) {
    const kinematics::JointInfo& joint = model.joint(name);
    const auto [lower, upper] = robot.joint_range_rad(name);
    EXPECT_EQ(lower, joint.lower) << name;
    EXPECT_EQ(upper, joint.upper) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 26);  // 25 wire joints + RHipYawPitch
}

TEST(PhysicsModel, GeneratedMjcfHasTheCouplingAndAFreeTorso) {
  const std::string xml = generate_mjcf(test_config());
  EXPECT_NE(xml.find("<freejoint name=\"root\"/>"), std::string::npos);
  EXPECT_NE(xml.find("joint1=\"RHipYawPitch\" joint2=\"LHipYawPitch\""), std::string::npos);
  EXPECT_EQ(xml.find("<motor name=\"RHipYawPitch\""), std::string::npos) << "one motor for both hips";
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(PhysicsModel, MalformedMassesFileIsAnInputErrorNamingFileAndField) {
  std::ifstream in(source_path("config/robots/nao_masses.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string original = text.str();
  const std::string bad = std::regex_replace(original, std::regex("mass_kg: 0.60533"), "mass_kg: -0.6");
  ASSERT_NE(bad, original);
  PhysicsConfig config = test_config();
  config.masses_path = write_file("naoloop_bad_masses.yaml", bad);
  try {
    PhysicsRobot robot(config);
    FAIL() << "a negative mass was accepted";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), config.masses_path);
    EXPECT_NE(std::string(e.what()).find("links.Head.mass_kg"), std::string::npos) << e.what();
  }
  // A link the URDF does not have, and a missing one.
  const std::string unknown = std::regex_replace(original, std::regex("  Head:"), "  Tail:");
  config.masses_path = write_file("naoloop_unknown_link.yaml", unknown);
  try {
    generate_mjcf(config);
    FAIL() << "an unknown link was accepted";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("links.Tail"), std::string::npos) << e.what();
  }
}

std::string public_urdf_path() {
  for (const char* candidate :
       {"/../shared/reference/nao-public.urdf", "/../../shared/reference/nao-public.urdf"}) {
    if (std::filesystem::exists(std::string(NAOLOOP_SOURCE_DIR) + candidate)) {
      return std::string(NAOLOOP_SOURCE_DIR) + candidate;
    }
  }
  return "";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PhysicsModel, MassesMatchThePublicNaoUrdf) {
  const std::string path = public_urdf_path();
  if (path.empty()) GTEST_SKIP() << "shared/reference/nao-public.urdf is not beside the source tree";
  const std::string urdf = read_text(path);
  for (const auto& [link, mass_com] : masses_from_yaml()) {
    const std::regex pattern("<link name=\"" + link + "\">\\s*<inertial>\\s*<mass value=\"([^\"]+)\"");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(urdf, match, pattern)) << link;
    EXPECT_DOUBLE_EQ(std::stod(match[1]), mass_com.first) << link;
  }
}

// Removes every `open ... close` span from the text.
std::string without(std::string text, const std::string& open, const std::string& close) {
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    const std::size_t end = text.find(close, at);
    text.erase(at, end == std::string::npos ? std::string::npos : end + close.size() - at);
  }
  return text;
}

// The public URDF loaded by MuJoCo shows 4.26 kg: not missing links, but its jointless torso fused into
// the world body. Its bodies that move weigh exactly the masses file's total minus the torso.
TEST(PhysicsModel, ThePublicUrdfInMujocoLacksOnlyItsTorso) {
  const std::string path = public_urdf_path();
  if (path.empty()) GTEST_SKIP() << "shared/reference/nao-public.urdf is not beside the source tree";
  std::string urdf = read_text(path);
  urdf = urdf.substr(urdf.find("<robot"));
  urdf =
      without(without(without(urdf, "<!--", "-->"), "<visual>", "</visual>"), "<collision>", "</collision>");
  const std::string stripped = (std::filesystem::temp_directory_path() / "naoloop_public_nao.urdf").string();
  std::ofstream(stripped) << urdf;
  char error[1000] = "";
  mjModel* model = mj_loadXML(stripped.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(model, nullptr) << error;
  const double loaded_kg = mj_getTotalmass(model);
  mj_deleteModel(model);
  const auto masses = masses_from_yaml();
  double total_kg = 0.0;
  for (const auto& [link, mass_com] : masses) total_kg += mass_com.first;
  EXPECT_NEAR(loaded_kg, 4.26, 0.01);
  EXPECT_NEAR(loaded_kg, total_kg - masses.at("torso").first, 1e-3);  // finger links: 2e-6 kg each
}

}  // namespace
}  // namespace naoloop::physics
