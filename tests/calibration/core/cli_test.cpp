// The `naoloop fk` and `naoloop solve` commands, when the tool has been built.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "platform/kinematics/robot_model.h"
#include "support/process_helpers.h"
#include "test_support.h"

namespace naoloop::calibration {
namespace {

using test::run_shell;

std::string tool() { return std::string(NAOLOOP_BIN_DIR) + "/naoloop"; }

TEST(Cli, FkAgreesWithThePublicUrdf) {
  if (!std::filesystem::exists(tool())) GTEST_SKIP() << "no " << tool();
  std::string out;
  const std::string joints = "HeadYaw=0.3,HeadPitch=-0.2,LHipYawPitch=-0.1,LHipRoll=0.1,LKneePitch=0.8";
  ASSERT_EQ(
      run_shell(tool() + " fk --from l_sole --to CameraTop_optical_frame --joints " + joints + " --json",
                &out),
      0)
      << out;
  const auto j = nlohmann::json::parse(out);
  if (std::filesystem::exists(testing::public_urdf_path())) {
    const kinematics::RobotModel reference =
        kinematics::RobotModel::from_urdf_file(testing::public_urdf_path());
    const kinematics::Transformd t = reference.transform("l_sole", "CameraTop_optical_frame",
                                                         {{"HeadYaw", 0.3},
                                                          {"HeadPitch", -0.2},
                                                          {"LHipYawPitch", -0.1},
                                                          {"LHipRoll", 0.1},
                                                          {"LKneePitch", 0.8}});
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["matrix"][r][c].get<double>(), t.rotation(r, c), 1e-9);
      EXPECT_NEAR(j["matrix"][r][3].get<double>(), t.translation(r), 1e-9);
    }
  }
  EXPECT_EQ(run_shell(tool() + " fk --from torso --to nowhere", &out), 2) << out;
  EXPECT_NE(out.find("naoloop fk: "), std::string::npos) << out;
}

TEST(Cli, SolveRefusesRepeatedOrImpossibleSamplesAsBadInput) {
  if (!std::filesystem::exists(tool())) GTEST_SKIP() << "no " << tool();
  const std::string dir = ::testing::TempDir() + "/naoloop_cli_bad_samples";
  std::filesystem::create_directories(dir);
  SampleSet repeated = testing::synthetic(ParamVector{}, 0.3);
  for (std::size_t i = 0, n = repeated.samples.size(); i < n; ++i) {
    repeated.samples.push_back(repeated.samples[i]);
    repeated.samples.back().id += "b";
  }
  write_samples_file(repeated, dir + "/repeated.json");
  std::string out;
  EXPECT_EQ(run_shell(tool() + " solve --samples " + dir + "/repeated.json", &out), 2) << out;
  EXPECT_NE(out.find(dir + "/repeated.json: sample 20 ('s00b')"), std::string::npos) << out;
  EXPECT_NE(out.find("repeats sample 0 ('s00')"), std::string::npos) << out;

  SampleSet impossible = testing::synthetic(ParamVector{});
  impossible.samples[2].joint_angles_rad["RKneePitch"] = -2.0;
  write_samples_file(impossible, dir + "/impossible.json");
  EXPECT_EQ(run_shell(tool() + " solve --samples " + dir + "/impossible.json", &out), 2) << out;
  EXPECT_NE(out.find("sample 2 ('s02'): joint_angles_rad.RKneePitch"), std::string::npos) << out;
}

TEST(Cli, SolveRecoversAndExports) {
  if (!std::filesystem::exists(tool())) GTEST_SKIP() << "no " << tool();
  const ParamVector hidden = random_offsets(CalibrationSettings::defaults().enabled, 3 * testing::kDeg, 41);
  const std::string dir = ::testing::TempDir() + "/naoloop_cli_solve";
  std::filesystem::create_directories(dir);
  write_samples_file(testing::synthetic(hidden), dir + "/samples.json");
  std::string out;
  ASSERT_EQ(run_shell(tool() + " solve --samples " + dir + "/samples.json --json " + dir +
                          "/result.json --export-dir " + dir,
                      &out),
            0)
      << out;
  EXPECT_NE(out.find("ACCEPTED"), std::string::npos) << out;
  EXPECT_NE(out.find("HipYawPitch: one motor"), std::string::npos) << out;
  for (const char* file : {"result.json", "nao_calibrated.urdf", "jointCalibration.cfg",
                           "cameraCalibration.cfg", "calibration.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  const auto result = nlohmann::json::parse(std::ifstream(dir + "/result.json"));
  for (const auto& p : result["parameters"]) {
    if (p["estimated"].get<bool>()) {
      EXPECT_NEAR(p["estimate_deg"].get<double>(), p["truth_deg"].get<double>(), 1e-6) << p["name"];
    }
  }
  std::ofstream(dir + "/broken.json")
      << R"({"format": "naoloop-calibration-samples", "version": 1, "robot_id": "r",
      "samples": [{"camera": "left", "joint_angles_rad": {}, "corners": []}]})";
  EXPECT_EQ(run_shell(tool() + " solve --samples " + dir + "/broken.json", &out), 2) << out;
  EXPECT_NE(out.find("naoloop solve: "), std::string::npos) << out;
  EXPECT_NE(out.find("unknown camera 'left'"), std::string::npos) << out;
}

}  // namespace
}  // namespace naoloop::calibration
