// The percept models' file: the shipped file is the built-in models, and a bad file is refused with
// the file and the field named.
#include "localization/percepts/percept_models_file.h"

#include <gtest/gtest.h>

#include <string>

#include "platform/util/input_error.h"

namespace naoloop::percepts {
namespace {

const std::string kShipped = std::string(NAOLOOP_SOURCE_DIR) + "/config/localization/percept_models.yaml";

TEST(PerceptModelsFile, TheShippedFileIsTheBuiltInModels) {
  const PerceptModels file = load_percept_models(kShipped);
  const CalibrationAwareParameters aware;
  const FixedCovarianceParameters fixed;
  EXPECT_DOUBLE_EQ(file.calibration_aware.pixel_stddev_px, aware.pixel_stddev_px);
  EXPECT_EQ(file.calibration_aware.tilt_estimate_stddev_rad, aware.tilt_estimate_stddev_rad);
  EXPECT_DOUBLE_EQ(file.calibration_aware.min_stddev_m, aware.min_stddev_m);
  EXPECT_EQ(file.calibration_aware.uncalibrated.camera_top_stddev_rad,
            aware.uncalibrated.camera_top_stddev_rad);
  EXPECT_EQ(file.calibration_aware.uncalibrated.camera_bottom_stddev_rad,
            aware.uncalibrated.camera_bottom_stddev_rad);
  EXPECT_EQ(file.calibration_aware.uncalibrated.inertial_stddev_rad, aware.uncalibrated.inertial_stddev_rad);
  EXPECT_EQ(file.fixed.torso_rotation_stddev_rad, fixed.torso_rotation_stddev_rad);
  EXPECT_DOUBLE_EQ(file.fixed.pixel_stddev_px, fixed.pixel_stddev_px);
  EXPECT_DOUBLE_EQ(file.intersection_orientation_stddev_rad, 0.1);
}

std::string error_of(const std::string& text) {
  try {
    parse_percept_models(text, "models.yaml");
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptModelsFile, ABadValueIsNamed) {
  const std::string good = R"(
calibration_aware:
  pixel_stddev_px: 1.0
  tilt_estimate_stddev_rad: [0.004, 0.006]
  min_stddev_m: 0.01
  uncalibrated:
    camera_top_stddev_rad: [0.017, 0.052, 0.017]
    camera_bottom_stddev_rad: [0.017, 0.052, 0.017]
    inertial_stddev_rad: [0.017, 0.017]
fixed:
  pixel_stddev_px: 1.0
  torso_rotation_stddev_rad: [0.02, 0.06]
  min_stddev_m: 0.01
intersection_orientation_stddev_rad: 0.1
)";
  EXPECT_EQ(error_of(good), "");
  std::string bad = good;
  bad.replace(bad.find("[0.02, 0.06]"), 12, "[0.02, -0.06]");
  EXPECT_NE(error_of(bad).find("torso_rotation_stddev_rad"), std::string::npos) << error_of(bad);
  bad = good;
  bad.replace(bad.find("[0.017, 0.017]"), 14, "[0.017]");
  EXPECT_NE(error_of(bad).find("inertial_stddev_rad"), std::string::npos) << error_of(bad);
  EXPECT_NE(error_of(good + "extra: 1\n").find("extra"), std::string::npos);
  EXPECT_NE(error_of("fixed: {}\n").find("calibration_aware"), std::string::npos);
}

}  // namespace
}  // namespace naoloop::percepts
