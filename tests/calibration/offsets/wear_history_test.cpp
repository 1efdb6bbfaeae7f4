// The archive keeps each joint's measured play per version, so a team sees a joint wearing.
#include "calibration/offsets/wear_history.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "calibration/offsets/offsets_archive.h"
#include "calibration/offsets/robot_offsets.h"

namespace naoloop::offsets {
namespace {

namespace fs = std::filesystem;

RobotOffsets with_play(const std::string& robot, double knee_play_rad, const std::string& session) {
  RobotOffsets o;
  o.robot_id = robot;
  o.session_id = session;
  o.station_id = "laptop";
  o.accepted = true;
  o.verdict = "accepted";
  o.parameters = {{"LKneePitch", 0.0, 1e-4},
                  {"Backlash/LKneePitch", knee_play_rad, 2e-4},
                  {"Backlash/HipYawPitch", 0.002, 3e-4}};
  return o;
}

TEST(WearHistory, TheArchiveKeepsEachJointsPlayPerVersionOldestFirst) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-wear-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  OffsetsArchive archive(dir.string());
  archive.store_next(with_play("nao-3", 0.003, "week1"));
  RobotOffsets plain = with_play("nao-3", 0.0, "no-backlash");
  plain.parameters.resize(1);  // a session without --measure-backlash
  archive.store_next(plain);
  archive.store_next(with_play("nao-3", 0.006, "week3"));
  archive.store_next(with_play("nao-4", 0.001, "other robot"));

  const WearHistory h = wear_history("nao-3", archive.history("nao-3"));
  EXPECT_EQ(h.versions, 3);
  ASSERT_EQ(h.joints.size(), 2u);
  const auto& knee = h.joints.at("LKneePitch");
  ASSERT_EQ(knee.size(), 2u);
  EXPECT_EQ(knee[0].version, 1u);
  EXPECT_EQ(knee[1].version, 3u);
  EXPECT_DOUBLE_EQ(knee[0].play_rad, 0.003);
  EXPECT_DOUBLE_EQ(knee[1].play_rad, 0.006);
  EXPECT_DOUBLE_EQ(knee[1].stddev_rad, 2e-4);
  EXPECT_EQ(knee[1].session_id, "week3");
  fs::remove_all(dir);
}

TEST(WearHistory, PlayIsStoredBesideTheOffsetsButOnlyForJointsWithAReading) {
  RobotOffsets o = with_play("nao-3", 0.004, "s");
  EXPECT_NO_THROW(validate(o));
  const RobotOffsets back = from_yaml(to_yaml(o));
  ASSERT_EQ(back.parameters.size(), 3u);
  EXPECT_EQ(back.parameters[1].name, "Backlash/LKneePitch");
  EXPECT_NEAR(back.parameters[1].value_rad, 0.004, 1e-9);
  o.parameters.push_back({"Backlash/LElbowYawX", 0.001, 1e-4});
  EXPECT_THROW(validate(o), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::offsets
