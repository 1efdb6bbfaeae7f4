#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "calibration/offsets/offsets_archive.h"
#include "calibration/offsets/robot_offsets.h"
#include "support/process_helpers.h"

namespace naoloop::offsets {
namespace {

namespace fs = std::filesystem;

RobotOffsets sample_offsets(const std::string& robot = "nao-7") {
  RobotOffsets o;
  o.robot_id = robot;
  o.version = 4;
  o.station_id = "laptop";
  o.session_id = "s1";
  o.stamp_ns = 1797000000000000000ull;
  for (std::size_t i = 0; i < o.joint_offset_rad.size(); ++i) {
    o.joint_offset_rad[i] = 0.001 * static_cast<double>(i) - 0.01;
    o.joint_stddev_rad[i] = 1e-4 * static_cast<double>(i);
  }
  o.camera_top_rpy_rad = {0.01, -0.02, 0.003};
  o.camera_bottom_rpy_rad = {-0.004, 0.05, 0.0};
  o.inertial_offset_rad = {0.002, -0.003};
  // Named estimates restate the arrays: HipYawPitch is LHipYawPitch (index 7), ImuRoll the negated
  // inertial roll offset.
  o.parameters = {{"HipYawPitch", o.joint_offset_rad[7], 0.0004},
                  {"TopCameraY", -0.02, 0.0001},
                  {"ImuRoll", -0.002, 1e-4},
                  {"RHipYawPitchDelta", 0.001, 1e-4}};
  o.rms_reprojection_px = 0.31;
  o.max_reprojection_px = 1.2;
  o.samples = 8;
  o.accepted = true;
  o.verdict = "accepted";
  return o;
}

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("offsets-test-" + name); }

TEST(RobotOffsets, YamlRoundTripKeepsEveryValue) {
  const RobotOffsets o = sample_offsets();
  const RobotOffsets back = from_yaml(to_yaml(o));
  EXPECT_EQ(back.robot_id, o.robot_id);
  EXPECT_EQ(back.version, o.version);
  EXPECT_EQ(back.stamp_ns, o.stamp_ns);
  for (std::size_t i = 0; i < o.joint_offset_rad.size(); ++i) {
    EXPECT_NEAR(back.joint_offset_rad[i], o.joint_offset_rad[i], 1e-15);
    EXPECT_NEAR(back.joint_stddev_rad[i], o.joint_stddev_rad[i], 1e-15);
  }
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(back.camera_bottom_rpy_rad[k], o.camera_bottom_rpy_rad[k], 1e-15);
  EXPECT_NEAR(back.inertial_offset_rad[1], o.inertial_offset_rad[1], 1e-15);
  ASSERT_EQ(back.parameters.size(), 4u);
  EXPECT_EQ(back.parameters[0].name, "HipYawPitch");
  EXPECT_TRUE(back.accepted);
}

TEST(RobotOffsets, RejectsBadValuesNamingThem) {
  RobotOffsets o = sample_offsets();
  o.joint_offset_rad[8] = std::nan("");
  try {
    validate(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LHipRoll"), std::string::npos) << e.what();
  }
  o = sample_offsets();
  o.camera_top_rpy_rad[1] = 1.0;  // 57 deg
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = sample_offsets("../etc");
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = sample_offsets("");
  EXPECT_THROW(validate(o), std::invalid_argument);
}

TEST(RobotOffsets, MalformedFilesAreRejectedNamingTheProblem) {
  EXPECT_THROW(from_yaml("robot_id: [unclosed"), std::invalid_argument);
  try {
    from_yaml("robot_id: nao-1\nversion: 2\n", "f.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joints_deg"), std::string::npos) << e.what();
  }
  try {
    from_yaml("robot_id: nao-1\nversion: 2\njoints_deg:\n  LElbowKnee: {offset: 1}\n", "f.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LElbowKnee"), std::string::npos) << e.what();
  }
  try {
    from_yaml("robot_id: nao-1\nversion: two\njoints_deg: {}\n", "f.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
}

// The message of from_yaml(text), or "" if it was accepted.
std::string refusal(const std::string& text) {
  try {
    from_yaml(text, "f.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RobotOffsets, AFileCutShortAnywhereIsRefusedNotReadAsZeros) {
  const std::string full = to_yaml(sample_offsets());
  ASSERT_EQ(refusal(full), "");
  // Cut after every line but the last: each prefix lacks a value the robot applies.
  std::size_t refused = 0, cuts = 0;
  for (std::size_t at = full.find('\n'); at + 1 < full.size(); at = full.find('\n', at + 1)) {
    // The named estimates (the last key) are optional: a cut before them leaves a complete file.
    if (full.compare(at + 1, 14, "parameters_deg") == 0) break;
    const std::string prefix = full.substr(0, at + 1);
    ++cuts;
    if (!refusal(prefix).empty()) ++refused;
  }
  EXPECT_GT(cuts, 30u);
  EXPECT_EQ(refused, cuts);
  EXPECT_NE(refusal(std::regex_replace(full, std::regex("  RAnkleRoll: .*\n"), "")).find("RAnkleRoll"),
            std::string::npos);
  EXPECT_NE(refusal(std::regex_replace(full, std::regex(", stddev: [^}]*\\}"), "}")).find("stddev"),
            std::string::npos);
}

TEST(RobotOffsets, InconsistentOrUnknownContentIsRefusedNamingIt) {
  RobotOffsets o = sample_offsets();
  o.parameters[0].value_rad += 0.01;  // HipYawPitch no longer the applied LHipYawPitch offset
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = sample_offsets();
  o.parameters.push_back(o.parameters[1]);
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = sample_offsets();
  o.parameters.push_back({"CameraTop.pitch", 0.0, 0.0});
  EXPECT_THROW(validate(o), std::invalid_argument);
  const std::string full = to_yaml(sample_offsets());
  EXPECT_NE(refusal(std::regex_replace(full, std::regex("camera_top_deg"), "camera_tpo_deg"))
                .find("camera_tpo_deg"),
            std::string::npos);
  EXPECT_NE(refusal(std::regex_replace(full, std::regex("name: ImuRoll, value: [^,]*"),
                                       "name: ImuRoll, value: 0.5"))
                .find("ImuRoll"),
            std::string::npos);
}

TEST(RobotOffsets, NonFiniteValuesAnywhereAreRefused) {
  const std::string full = to_yaml(sample_offsets());
  for (const char* pattern : {"(HeadYaw: \\{offset: )[^,]*", "(LHipRoll: \\{offset: [^,]*, stddev: )[^}]*",
                              "(rms_reprojection_px: ).*", "(name: TopCameraY, value: )[^,]*"}) {
    for (const char* bad : {".nan", ".inf", "-.inf"}) {
      const std::string text = std::regex_replace(full, std::regex(pattern), std::string("$1") + bad);
      ASSERT_NE(text, full) << pattern;
      EXPECT_NE(refusal(text), "") << pattern << " " << bad;
    }
  }
}

TEST(OffsetsArchive, AVersionFileInTheWrongPlaceIsSkipped) {
  const fs::path dir = fresh_dir("misplaced");
  OffsetsArchive archive(dir.string());
  archive.store_next(sample_offsets("nao-4"));
  RobotOffsets other = sample_offsets("nao-5");
  other.version = 2;
  save_offsets((dir / "nao-4" / "v000002.yaml").string(), other);  // another robot's offsets
  RobotOffsets renumbered = sample_offsets("nao-4");
  renumbered.version = 9;
  save_offsets((dir / "nao-4" / "v000003.yaml").string(), renumbered);  // a name that is not its version
  ASSERT_TRUE(archive.latest("nao-4"));
  EXPECT_EQ(archive.latest("nao-4")->version, 1u);
  EXPECT_EQ(archive.history("nao-4").size(), 1u);
  fs::remove_all(dir);
}

TEST(RobotOffsets, AtomicWriteReplacesTheFileAndLeavesNoTemporaries) {
  const fs::path dir = fresh_dir("atomic");
  const std::string path = (dir / "offsets.yaml").string();
  save_offsets(path, sample_offsets());
  RobotOffsets next = sample_offsets();
  next.version = 5;
  save_offsets(path, next);
  EXPECT_EQ(load_offsets(path).version, 5u);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "offsets.yaml");
  }
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(RobotOffsets, AFailedWriteKeepsTheOldFile) {
  const fs::path dir = fresh_dir("failed");
  const std::string path = (dir / "offsets.yaml").string();
  save_offsets(path, sample_offsets());
  RobotOffsets bad = sample_offsets();
  bad.joint_offset_rad[0] = INFINITY;
  EXPECT_THROW(save_offsets(path, bad), std::invalid_argument);
  EXPECT_EQ(load_offsets(path).version, 4u);
  fs::remove_all(dir);
}

TEST(OffsetsArchive, VersionsGrowAndRevertRestoresThePreviousOne) {
  const fs::path dir = fresh_dir("archive");
  OffsetsArchive archive(dir.string());
  RobotOffsets a = sample_offsets("nao-1");
  a.joint_offset_rad[8] = 0.01;
  EXPECT_EQ(archive.store_next(a).version, 1u);
  a.joint_offset_rad[8] = 0.02;
  EXPECT_EQ(archive.store_next(a).version, 2u);
  archive.store_next(sample_offsets("nao-2"));
  EXPECT_EQ(archive.robots(), (std::vector<std::string>{"nao-1", "nao-2"}));
  const RobotOffsets reverted = archive.revert("nao-1");
  EXPECT_EQ(reverted.version, 3u);
  EXPECT_DOUBLE_EQ(archive.latest("nao-1")->joint_offset_rad[8], 0.01);
  EXPECT_EQ(archive.history("nao-1").size(), 3u);
  EXPECT_THROW(archive.revert("nao-2"), std::invalid_argument);
  // Adopting an older or equal version changes nothing; a newer one is stored as is.
  RobotOffsets old = sample_offsets("nao-1");
  old.version = 2;
  EXPECT_FALSE(archive.adopt(old));
  old.version = 9;
  EXPECT_TRUE(archive.adopt(old));
  EXPECT_EQ(archive.latest("nao-1")->version, 9u);
  fs::remove_all(dir);
}

TEST(OffsetsArchive, AFileNameWithASignOrASpaceDoesNotNumberTheNextVersion) {
  // sscanf("%6u") reads "v-00001" as version 4294967295 (the next one wraps to 0) and "v+00007" as 7.
  for (const char* stray : {"v-00001.yaml", "v+00007.yaml", "v 00007.yaml"}) {
    const fs::path dir = fresh_dir("signed");
    OffsetsArchive archive(dir.string());
    archive.store_next(sample_offsets("nao-6"));
    std::ofstream(dir / "nao-6" / stray) << "robot_id: nao-6\n";
    EXPECT_EQ(archive.store_next(sample_offsets("nao-6")).version, 2u) << stray;
    fs::remove_all(dir);
  }
}

TEST(OffsetsArchive, ABrokenVersionFileIsSkippedNotDeleted) {
  const fs::path dir = fresh_dir("broken");
  OffsetsArchive archive(dir.string());
  archive.store_next(sample_offsets("nao-3"));
  std::ofstream(dir / "nao-3" / "v000002.yaml") << "robot_id: nao-3\nversion: [";
  EXPECT_EQ(archive.latest("nao-3")->version, 1u);
  EXPECT_TRUE(fs::exists(dir / "nao-3" / "v000002.yaml"));
  // The next version goes after the unreadable one instead of over it.
  EXPECT_EQ(archive.store_next(sample_offsets("nao-3")).version, 3u);
  EXPECT_TRUE(fs::exists(dir / "nao-3" / "v000002.yaml"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop::offsets
