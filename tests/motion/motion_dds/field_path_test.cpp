// Field paths into a message's JSON view, as `naoloop bag plot --field` takes them.
#include "platform/dds/field_path.h"

#include <gtest/gtest.h>

#include "platform/util/input_error.h"

namespace naoloop::dds {
namespace {

using json = nlohmann::ordered_json;

const json kMessage = json::parse(R"({
  "robot_id": "nao-1", "stamp_ns": 17, "moving": true,
  "gyro_rad_s": [0.1, -0.2, 0.3],
  "position_rad": {"HeadYaw": 1.5, "HeadPitch": 2.5, "LShoulderPitch": 3.5, "LShoulderRoll": 4.5},
  "terms": {"pitch_error_rad": -0.04, "pitch.p": 0.5},
  "samples": [{"name": "a", "value": 1}, {"name": "b", "value": 2, "nested": {"x": [7, 8]}}]
})");

double at(const std::string& path) {
  const auto v = FieldPath(path, "--field").number_in(kMessage);
  EXPECT_TRUE(v.has_value()) << path;
  return v.value_or(-1e9);
}

TEST(FieldPath, ReachesMembersArrayElementsMapPositionsAndNamedEntries) {
  EXPECT_EQ(at("stamp_ns"), 17.0);
  EXPECT_EQ(at("moving"), 1.0);
  EXPECT_EQ(at("gyro_rad_s[1]"), -0.2);
  EXPECT_EQ(at("position_rad[3]"), 4.5);  // the 4th joint in the map's (wire) order
  EXPECT_EQ(at("position_rad.HeadPitch"), 2.5);
  EXPECT_EQ(at("terms.pitch_error_rad"), -0.04);
  EXPECT_EQ(at("terms[name=pitch.p]"), 0.5);  // a name with a dot, through a selector
  EXPECT_EQ(at("samples[name=b].value"), 2.0);
  EXPECT_EQ(at("samples[1].nested.x[1]"), 8.0);
}

TEST(FieldPath, MissingOrTextValuesAreNotNumbers) {
  for (const char* path : {"robot_id", "nothing", "gyro_rad_s[3]", "position_rad[4]", "samples[name=c].value",
                           "terms.nothing", "gyro_rad_s.x", "samples"}) {
    EXPECT_FALSE(FieldPath(path, "--field").number_in(kMessage).has_value()) << path;
  }
  EXPECT_NE(FieldPath("robot_id", "--field").find_in(kMessage), nullptr);
  EXPECT_EQ(FieldPath("nothing", "--field").find_in(kMessage), nullptr);
}

TEST(FieldPath, MalformedPathsNameTheFlag) {
  for (const char* path : {"", "a..b", ".a", "a.", "a[", "a[]", "a]", "a[x]", "a[=1]", "a[k=]", "a[0]b",
                           "a[99999999999999999999]"}) {
    try {
      FieldPath(path, "--field");
      FAIL() << "'" << path << "' parsed";
    } catch (const util::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--field"), std::string::npos) << e.what();
    }
  }
}

TEST(FieldPath, AnIndexTooLargeForAnArrayPositionIsAnInputErrorNamingTheFlag) {
  // std::stoull threw std::out_of_range, which no boundary turns into exit code 2.
  try {
    FieldPath("position_rad[18446744073709551616]", "--field");
    FAIL() << "an index past 2^64 parsed";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), "--field");
    EXPECT_NE(std::string(e.what()).find("18446744073709551616"), std::string::npos) << e.what();
  }
}

TEST(FieldPath, NumericPathsListEveryNumberInOrder) {
  const auto paths = numeric_paths(kMessage);
  ASSERT_GE(paths.size(), 4u);
  EXPECT_EQ(paths[0], "stamp_ns");
  EXPECT_EQ(paths[1], "moving");
  EXPECT_EQ(paths[2], "gyro_rad_s[0]");
  EXPECT_NE(std::find(paths.begin(), paths.end(), "samples[1].nested.x[0]"), paths.end());
  EXPECT_EQ(std::find(paths.begin(), paths.end(), "robot_id"), paths.end());
}

}  // namespace
}  // namespace naoloop::dds
