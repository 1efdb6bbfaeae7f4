// Exports: the calibrated URDF reproduces the calibrated model; B-Human and YAML files.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "calibration/core/exports.h"
#include "test_support.h"

namespace naoloop::calibration {
namespace {

using testing::default_setup;
using testing::kDeg;

CalibrationResult fake_result(const ParamVector& estimate) {
  CalibrationResult r;
  r.robot_id = "nao-test";
  r.estimate_rad = estimate;
  r.enabled = CalibrationSettings::defaults().enabled;
  r.std_rad.fill(0.01 * kDeg);
  r.verdict.accepted = true;
  r.hip_yaw_pitch_model = hip_yaw_pitch_model(r.enabled);
  return r;
}

void expect_urdf_reproduces_model(const kinematics::NaoModel& nao, const ParamVector& p) {
  const kinematics::RobotModel calibrated =
      kinematics::RobotModel::from_urdf_string(calibrated_urdf(nao, fake_result(p)), "calibrated");
  const kinematics::FeetPlacement feet;
  const MeasurementModel model(nao, feet);
  SampleKinematics k;
  k.left_rad = {0.05, 0.1, -0.5, 1.0, -0.5, -0.1};
  k.right_rad = {0.05, -0.1, -0.6, 1.1, -0.45, 0.1};
  k.head_rad = {0.2, 0.3};
  std::map<std::string, double> q;
  for (int i = 0; i < 6; ++i) q[kinematics::kLeftLegJointNames[i]] = k.left_rad[i];
  for (int i = 1; i < 6; ++i) q[kinematics::kRightLegJointNames[i]] = k.right_rad[i];
  q["HeadYaw"] = k.head_rad[0];
  q["HeadPitch"] = k.head_rad[1];
  for (kinematics::CameraId cam : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
    k.camera = cam;
    const kinematics::Transformd expected =
        feet.left_sole_in_feet.inverse() * model.optical_in_feet(p.data(), k);  // T_lsole_optical
    const kinematics::Transformd actual = calibrated.transform("l_sole", nao.optical_frame(cam), q, true);
    EXPECT_LT((expected.translation - actual.translation).norm(), 1e-11);
    EXPECT_LT(Eigen::AngleAxisd(expected.rotation.transpose() * actual.rotation).angle(), 1e-11);
  }
  // The mimic RHipYawPitch carries the shared offset through its own calibration tag.
  const kinematics::Transformd rsole = calibrated.transform("torso", "r_sole", q, true);
  const kinematics::Transformd expected_rsole =
      model.torso_in_feet(p.data(), k).inverse() * model.right_sole_in_feet(p.data(), k);
  EXPECT_LT((rsole.translation - expected_rsole.translation).norm(), 1e-11);
}

TEST(Exports, CalibratedUrdfReproducesTheCalibratedModel) {
  const ParamVector p = random_offsets(CalibrationSettings::defaults().enabled, 5 * kDeg, 31);
  expect_urdf_reproduces_model(default_setup().model, p);
  const std::string public_urdf = testing::public_urdf_path();
  if (std::filesystem::exists(public_urdf)) {  // a URDF with meshes and many fixed frames
    expect_urdf_reproduces_model(kinematics::NaoModel::load(public_urdf), p);
  }
}

TEST(Exports, BHumanAndYamlFiles) {
  ParamVector p{};
  p[kLKneePitch] = 2.0 * kDeg;
  p[kHipYawPitch] = -1.0 * kDeg;
  p[kBottomCameraY] = 0.5 * kDeg;
  p[kImuPitch] = 0.25 * kDeg;
  const CalibrationResult r = fake_result(p);
  const std::string joints = bhuman_joint_calibration(r);
  EXPECT_NE(joints.find("offsets = {"), std::string::npos);
  EXPECT_NE(joints.find("lKneePitch = -2.0000deg;"), std::string::npos) << joints;
  EXPECT_NE(joints.find("lHipYawPitch = 1.0000deg;"), std::string::npos);
  EXPECT_NE(joints.find("rHipYawPitch = 1.0000deg;"), std::string::npos);
  EXPECT_NE(joints.find("lShoulderPitch = 0.0000deg;"), std::string::npos);
  const std::string cameras = bhuman_camera_calibration(r);
  EXPECT_NE(cameras.find("lower = {x = 0.0000deg; y = 0.5000deg; z = 0.0000deg;}"), std::string::npos)
      << cameras;
  EXPECT_NE(cameras.find("bodyRotationCorrection = {x = 0.0000deg; y = -0.2500deg;}"), std::string::npos)
      << cameras;
  const YAML::Node yaml = YAML::Load(calibration_yaml(r));
  EXPECT_EQ(yaml["robot_id"].as<std::string>(), "nao-test");
  EXPECT_TRUE(yaml["accepted"].as<bool>());
  EXPECT_NEAR(yaml["parameters_deg"]["LKneePitch"]["estimate"].as<double>(), 2.0, 1e-9);
  EXPECT_TRUE(yaml["parameters_deg"]["RHipYawPitchDelta"]["std"].IsNull() ||
              yaml["parameters_deg"]["RHipYawPitchDelta"]["estimated"].as<bool>() == false);

  const std::string dir = ::testing::TempDir() + "/naoloop_exports";
  const ExportPaths paths = write_exports(dir, default_setup().model, r);
  for (const std::string& file : {paths.urdf, paths.joint_cfg, paths.camera_cfg, paths.yaml}) {
    EXPECT_TRUE(std::filesystem::exists(file)) << file;
  }
}

}  // namespace
}  // namespace naoloop::calibration
