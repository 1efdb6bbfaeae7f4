// What the report reads from the station's session directory: each sample's image and the offsets
// the robot ran with before, stored beside the samples and found again by a resumed session.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibration/core/samples.h"
#include "calibration/report/calibration_report.h"
#include "calibration/station/session_store.h"
#include "calibration/station/station_conversions.h"
#include "platform/dds/json_codec.h"
#include "platform/util/input_error.h"
#include "support/damaged_images.h"

namespace naoloop::station {
namespace {

namespace fs = std::filesystem;

msg::CalibrationSample wire_sample(std::uint32_t index) {
  msg::CalibrationSample m;
  m.robot_id("nao-9");
  m.session_id("20240101T000000");
  m.sample_index(index);
  m.stamp_ns(1000 + index);
  std::array<double, robot::kNumJoints> q{};
  // Each sample its own pose: a repeated sample is refused as input that fakes confidence.
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = 0.01 * static_cast<double>(i) + 0.001 * index;
  m.joint_position_rad(q);
  msg::MarkerDetection d;
  d.robot_id("nao-9");
  d.camera(msg::CAMERA_BOTTOM);
  d.image_stamp_ns(1000 + index);
  d.width_px(64);
  d.height_px(48);
  d.found(true);
  d.quality(1.0);
  std::vector<msg::MarkerCorner> corners(4);
  for (std::uint32_t c = 0; c < 4; ++c) {
    corners[c].id(c);
    corners[c].u_px(10.0 + c);
    corners[c].v_px(20.0 + c);
  }
  d.corners(corners);
  m.detection(d);
  return m;
}

class SessionImagesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naoloop-session-images-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SessionImagesTest, ASamplesImageIsStoredBesideItAndFoundAgainOnResume) {
  cv::Mat image(48, 64, CV_8UC3);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) image.at<cv::Vec3b>(r, c) = cv::Vec3b(r * 5, c * 4, (r + c) % 256);
  }
  {
    SessionStore store(dir_.string(), "nao-9", "20240101T000000");
    store.add(wire_sample(0));
    store.add(wire_sample(2));
    EXPECT_FALSE(store.has_image(2));
    EXPECT_TRUE(store.image(2).empty());
    store.add_image(2, image);
    EXPECT_TRUE(store.has_image(2));
    EXPECT_FALSE(store.has_image(0));
    EXPECT_THROW(store.add_image(0, cv::Mat()), std::runtime_error);
  }
  // A resumed session (a new store on the same directory) has the samples and the image.
  const SessionStore resumed(dir_.string(), "nao-9", "20240101T000000");
  ASSERT_EQ(resumed.samples().size(), 2u);
  const cv::Mat back = resumed.image(2);
  ASSERT_EQ(back.size(), image.size());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0);  // PNG is lossless
  // The stored session names the image, relative to its directory, for `naoloop solve` and the report.
  const calibration::SampleSet set = read_session_samples(resumed.dir());
  ASSERT_EQ(set.samples.size(), 2u);
  EXPECT_EQ(set.samples[0].image_path, "");
  EXPECT_EQ(set.samples[1].image_path, "images/0002.png");
  const auto images = report::load_sample_images(set, resumed.dir());
  ASSERT_EQ(images.size(), 2u);
  EXPECT_TRUE(images[0].empty());
  EXPECT_EQ(images[1].size(), image.size());
}

TEST_F(SessionImagesTest, ADamagedStoredImageIsRefusedNamingTheFileNotDrawnAsHalfAnImage) {
  SessionStore store(dir_.string(), "nao-9", "20240101T000000");
  store.add(wire_sample(2));
  store.add_image(2, test::textured_image());
  const std::string path = store.dir() + "/images/0002.png";
  const calibration::SampleSet set = read_session_samples(store.dir());
  const auto damage = [&](const test::ImageBytes& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  };
  // A stored image cut short (a disk full, a killed copy), one with a bad CRC, and a JPEG cut short
  // under the same name (a samples file may name images that the user recorded).
  for (const test::ImageBytes& bytes :
       {test::truncated_png(), test::png_with_bad_text_chunk_crc(), test::truncated_jpeg()}) {
    damage(bytes);
    try {
      store.image(2);
      ADD_FAILURE() << "the session store returned a damaged image";
    } catch (const util::InputError& e) {
      EXPECT_EQ(e.source(), path);
      EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
    }
    try {
      report::load_sample_images(set, store.dir());
      ADD_FAILURE() << "the report loaded a damaged image";
    } catch (const util::InputError& e) {
      EXPECT_EQ(e.source(), path);
      EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
    }
  }
}

TEST_F(SessionImagesTest, TheOffsetsBeforeTheSessionAreStoredWithIt) {
  SessionStore store(dir_.string(), "nao-9", "s");
  EXPECT_FALSE(store.before().has_value());
  BeforeOffsets before;
  before.params_rad[calibration::kLHipRoll] = 0.0123;
  before.params_rad[calibration::kTopCameraY] = -0.004;
  before.params_rad[calibration::kImuPitch] = 0.002;
  before.label = "offsets version 3";
  store.set_before(before);
  const auto stored = SessionStore(dir_.string(), "nao-9", "s").before();
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->label, "offsets version 3");
  for (int p = 0; p < calibration::kNumParams; ++p)
    EXPECT_DOUBLE_EQ(stored->params_rad[p], before.params_rad[p]);
  // A broken file is ignored rather than trusted.
  std::ofstream(store.dir() + "/before.json") << "{ broken";
  EXPECT_FALSE(store.before().has_value());
}

// A stored sample's file with one field replaced by `value` as written in JSON.
void damage_stored_sample(const std::string& file, const std::string& key, const std::string& value) {
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  std::string json = text.str();
  const std::string quoted = "\"" + key + "\": ";
  const std::size_t at = json.find(quoted);
  ASSERT_NE(at, std::string::npos) << key;
  const std::size_t begin = at + quoted.size();
  json.replace(begin, json.find_first_of(",\n}", begin) - begin, value);
  std::ofstream(file) << json;
}

TEST_F(SessionImagesTest, AStoredSampleWhoseNumbersDoNotFitTheirTypesIsSkippedNotWrapped) {
  // Each a damaged file on disk: nlohmann's get<std::uint32_t> reads 4294967299 as a sample 3, -3
  // as 4294967293, 3.7 as 3; the file is skipped with its field named, sample 2 alone is loaded.
  const std::vector<std::pair<std::string, std::string>> damages = {
      {"sample_index", "4294967299"},
      {"sample_index", "-3"},
      {"sample_index", "3.7"},
      {"stamp_ns", "-1"},
      {"width_px", "4294967360"},
      {"height_px", "-48"},
      {"id", "4294967296"},
      {"approach_sign", "65537"},
      {"image_sequence_number", "1.5"},
  };
  for (const auto& [key, value] : damages) {
    fs::remove_all(dir_);
    {
      SessionStore store(dir_.string(), "nao-9", "s");
      store.add(wire_sample(1));
      msg::CalibrationSample two = wire_sample(2);
      two.approach_sign(1);
      store.add(two);
    }
    damage_stored_sample((dir_ / "sessions/nao-9/s/wire/0001.json").string(), key, value);
    const SessionStore resumed(dir_.string(), "nao-9", "s");
    EXPECT_EQ(resumed.samples().size(), 1u) << key << ": " << value;
    const auto two = resumed.samples().find(2);
    ASSERT_NE(two, resumed.samples().end()) << key << ": " << value;
    EXPECT_EQ(two->second.stamp_ns(), 1002u) << key << ": " << value;  // sample 2's own file
  }
}

TEST_F(SessionImagesTest, ASampleWhoseCornerIdDoesNotFitTheSolversIntIsNotStored) {
  // A uint32 on the wire, an int in the solver: 4294967295 would be stored and solved as -1.
  SessionStore store(dir_.string(), "nao-9", "s");
  msg::CalibrationSample bad = wire_sample(1);
  bad.detection().corners().at(2).id(4294967295u);
  EXPECT_THROW(store.add(bad), std::invalid_argument);
  EXPECT_TRUE(store.samples().empty());
  EXPECT_FALSE(fs::exists(dir_ / "sessions/nao-9/s/wire/0001.json"));
  // Nor is such a file, written by an older station, loaded again.
  store.add(wire_sample(2));
  std::ofstream(dir_ / "sessions/nao-9/s/wire/0001.json") << dds::to_json(bad).dump(1);
  const SessionStore resumed(dir_.string(), "nao-9", "s");
  EXPECT_EQ(resumed.samples().size(), 1u);
  EXPECT_EQ(resumed.samples().count(2), 1u);
}

TEST(StationConversions, StoredOffsetsGiveBackTheParametersTheyWereMadeOf) {
  calibration::CalibrationResult result;
  result.robot_id = "nao-9";
  result.enabled.fill(true);
  result.enabled[calibration::kRHipYawPitchDelta] = false;
  for (int p = 0; p < calibration::kNumParams; ++p) {
    result.estimate_rad[p] = result.enabled[p] ? 0.001 * (p + 1) * (p % 2 ? -1 : 1) : 0.0;
    result.std_rad[p] = 0.0005;
  }
  result.verdict.accepted = true;
  const offsets::RobotOffsets stored = to_robot_offsets(result, "s", "station", 20);
  const calibration::ParamVector back = to_param_vector(stored);
  for (int p = 0; p < calibration::kNumParams; ++p) {
    EXPECT_DOUBLE_EQ(back[p], result.estimate_rad[p]) << calibration::kParamNames[p];
  }
  // Without the named parameters (an offsets file with the arrays only) the arrays give the same.
  offsets::RobotOffsets arrays_only = stored;
  arrays_only.parameters.clear();
  const calibration::ParamVector from_arrays = to_param_vector(arrays_only);
  for (int p = 0; p < calibration::kNumParams; ++p) {
    EXPECT_NEAR(from_arrays[p], result.estimate_rad[p], 1e-15) << calibration::kParamNames[p];
  }
}

}  // namespace
}  // namespace naoloop::station
