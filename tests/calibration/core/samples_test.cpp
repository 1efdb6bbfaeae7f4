// The samples file format.
#include "calibration/core/samples.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "calibration/core/sample_checks.h"
#include "platform/util/input_error.h"
#include "test_support.h"

namespace naoloop::calibration {
namespace {

using testing::kDeg;

void expect_error(const std::string& json, const std::string& fragment) {
  try {
    parse_samples_json(json, "test.json");
    FAIL() << "accepted: " << json.substr(0, 200);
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

TEST(SamplesFile, RepeatedSamplesAreRefusedWithTheFileNamed) {
  SampleSet set = testing::synthetic(ParamVector{}, 0.3);
  set.samples.push_back(set.samples[3]);
  set.samples.back().id = "s99";
  try {
    parse_samples_json(samples_to_json(set), "nao-23.json");
    FAIL() << "a copied sample was accepted";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), "nao-23.json");
    EXPECT_NE(std::string(e.what()).find("repeats sample 3 ('s03')"), std::string::npos) << e.what();
  }
}

TEST(SamplesFile, SampleAndCornerCountsAreBoundedBeforeTheyAreRead) {
  std::string many =
      R"({"format": "naoloop-calibration-samples", "version": 1, "robot_id": "r", "samples": [)";
  for (std::size_t i = 0; i <= kMaxSamples; ++i) many += std::string(i ? "," : "") + "{}";
  many += "]}";
  expect_error(many, "samples: 1001 samples, more than the limit of 1000");
  std::string corners = R"({"format": "naoloop-calibration-samples", "version": 1, "robot_id": "r",
      "samples": [{"camera": "top", "joint_angles_rad": {}, "corners": [)";
  for (std::size_t i = 0; i <= kMaxCornersPerSample; ++i) corners += std::string(i ? "," : "") + "{}";
  corners += "]}]}";
  expect_error(corners, "corners: 101 corners, more than the limit of 100");
}

TEST(SamplesFile, AnOversizedFileIsRefusedWithTheLimitNamed) {
  const std::string path = ::testing::TempDir() + "oversized_samples.json";
  {
    std::ofstream out(path);
    out << std::string(kMaxSamplesFileBytes + 1, ' ');
  }
  try {
    read_samples_file(path);
    FAIL() << "an oversized file was read";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(std::string(e.what()).find("more than the limit of 33554432 bytes"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(SamplesFile, NullJointReadingIsNamed) {
  SampleSet set = testing::synthetic(ParamVector{});
  std::string text = samples_to_json(set);
  const std::string key = "\"LKneePitch\": ";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = text.find_first_of(",\n}", at + key.size());
  text.replace(at + key.size(), end - at - key.size(), "null");
  expect_error(text, "test.json: sample 0 ('s00'): joint_angles_rad.LKneePitch: joint 'LKneePitch' is NaN");
}

// A valid samples file (synthetic samples) with one edit.
std::string with_field(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json doc = nlohmann::json::parse(samples_to_json(testing::synthetic(ParamVector{})));
  edit(doc);
  return doc.dump();
}

TEST(SamplesFile, AVersionThatWrapsToOneIsRefused) {
  // 2^32 + 1: an int reads it as 1.
  expect_error(with_field([](nlohmann::json& doc) { doc["version"] = 4294967297ULL; }),
               "'version' must be 1");
}

TEST(SamplesFile, ACornerIdThatDoesNotFitAnIntIsRefusedNamingTheField) {
  const auto corner_id = [](const nlohmann::json& id) {
    return with_field([&](nlohmann::json& doc) { doc["samples"][0]["corners"][2]["id"] = id; });
  };
  const std::string field =
      "test.json: sample 0 ('s00'): corners[2].id: must be an integer in [0, 2147483647], got ";
  expect_error(corner_id(4294967296ULL + 77), field + "4294967373");  // an int reads 77
  expect_error(corner_id(-4294967294LL), field + "-4294967294");      // an int reads 2
  expect_error(corner_id(3.7), field + "3.7");
  expect_error(corner_id(1e12), field + "1000000000000.0");
}

TEST(SamplesFile, AnApproachSignThatWrapsIsRefusedNamingTheField) {
  expect_error(with_field([](nlohmann::json& doc) { doc["samples"][1]["approach_sign"] = 4294967297ULL; }),
               "test.json: sample 1 ('s01'): approach_sign: must be an integer in [-1, 1], got 4294967297");
}

TEST(SamplesFile, AnImageSizeThatDoesNotFitAnIntIsRefusedNamingTheField) {
  const auto image_size = [](const nlohmann::json& width) {
    return with_field([&](nlohmann::json& doc) { doc["samples"][0]["image_size_px"] = {width, 240}; });
  };
  const std::string field =
      "test.json: sample 0 ('s00'): image_size_px[0]: must be an integer in [0, 8192], got ";
  expect_error(image_size(4294967297ULL), field + "4294967297");
  expect_error(image_size(-640), field + "-640");
  expect_error(image_size(640.5), field + "640.5");
  expect_error(image_size(true), field + "true");
}

}  // namespace
}  // namespace naoloop::calibration
