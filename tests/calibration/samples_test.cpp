// The samples file format.
#include "calibration_data/samples.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace naoloop::calibration {
namespace {

using testing::kDeg;

void expect_error(const std::string& json, const std::string& fragment) {
  try {
    parse_samples_json(json, "test.json");
    FAIL() << "accepted: " << json;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SamplesFile, RoundTrip) {
  ParamVector hidden{};
  hidden[kLHipRoll] = 1.5 * kDeg;
  SampleSet set = testing::synthetic(hidden, 0.3);
  set.samples[0].image_path = "images/s00.png";
  set.samples[1].image_width_px = 320;
  set.samples[1].image_height_px = 240;
  const SampleSet back = parse_samples_json(samples_to_json(set));
  ASSERT_EQ(back.samples.size(), set.samples.size());
  EXPECT_EQ(back.robot_id, set.robot_id);
  EXPECT_EQ(back.samples[0].image_path, "images/s00.png");
  EXPECT_EQ(back.samples[1].image_width_px, 320);
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const auto& a = set.samples[i];
    const auto& b = back.samples[i];
    EXPECT_EQ(a.camera, b.camera);
    EXPECT_EQ(a.joint_angles_rad, b.joint_angles_rad);
    ASSERT_EQ(a.corners.size(), b.corners.size());
    for (std::size_t k = 0; k < a.corners.size(); ++k) {
      EXPECT_EQ(a.corners[k].id, b.corners[k].id);
      EXPECT_EQ(a.corners[k].uv_px, b.corners[k].uv_px);
    }
    ASSERT_TRUE(b.inertial.has_value());
    EXPECT_EQ(a.inertial->pitch_rad, b.inertial->pitch_rad);
  }
  ASSERT_TRUE(back.truth_rad.has_value());
  EXPECT_NEAR((*back.truth_rad)[kLHipRoll], 1.5 * kDeg, 1e-15);
}

TEST(SamplesFile, MalformedFilesAreNamed) {
  expect_error("{", "not valid JSON");
  expect_error(R"({"format": "x", "version": 1, "robot_id": "r", "samples": []})", "format");
  expect_error(R"({"format": "naoloop-calibration-samples", "version": 2, "robot_id": "r", "samples": []})",
               "version");
  expect_error(R"({"format": "naoloop-calibration-samples", "version": 1, "samples": []})", "robot_id");
  expect_error(R"({"format": "naoloop-calibration-samples", "version": 1, "robot_id": "r",
                   "samples": [{"camera": "top", "joint_angles_rad": {"HeadYaw": "a"}, "corners": []}]})",
               "joint 'HeadYaw' is not a number");
  expect_error(R"({"format": "naoloop-calibration-samples", "version": 1, "robot_id": "r",
                   "samples": [{"camera": "top", "joint_angles_rad": {}, "corners": [{"id": 1, "u_px": 3}]}]})",
               "v_px");
  EXPECT_THROW(read_samples_file("/nonexistent/samples.json"), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::calibration
