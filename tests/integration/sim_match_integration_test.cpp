// naoloop sim-match with every robot's real processes (a short, bounded match): the JSON has every
// key, no process crashed, every robot's localization published poses paired with the world's
// truth, and the walk moved a robot. With --calibration station: the station calibrated the robot
// before kick-off and the match's own sensing took the station's offsets over DDS.
// Deterministic checks only: nothing here is timed.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "platform/recording/mcap_reader.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

const std::string kBin = NAOLOOP_BIN_DIR;
constexpr int kDomain = 61;
constexpr int kStationDomain = 70;

TEST(SimMatch, TwoRobotsPlayTheirOwnSoftwareAndReportEveryFigure) {
  const auto dir = test::fresh_dir("sim-match");
  const std::string json = (dir / "match.json").string();
  std::string output;
  const int status = test::run({kBin + "/naoloop", "sim-match", "--robots", "2", "--seconds", "12", "--seed",
                                "3", "--domain", std::to_string(kDomain), "--lola-dir",
                                (dir / "lola").string(), "--json", json, "--plots", (dir / "plots").string()},
                               &output);
  ASSERT_EQ(status, 0) << output;
  const nlohmann::json j = test::read_json(json);
  ASSERT_FALSE(j.is_null()) << output;
  for (const char* key : {"robots", "team", "calibration", "ball", "referee", "crashed_processes",
                          "missed_cycles", "sim_s", "wall_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"valid_claims_rate", "view_sync_rate"}) EXPECT_TRUE(j["team"].contains(key)) << key;
  for (const char* key : {"pickups", "carried"}) EXPECT_TRUE(j["referee"].contains(key)) << key;
  for (const char* key : {"mode", "seconds", "robots_accepted"})
    EXPECT_TRUE(j["calibration"].contains(key)) << key;
  EXPECT_EQ(j["calibration"]["mode"], "none");
  EXPECT_EQ(j["calibration"]["robots_accepted"], 0);
  for (const char* key : {"touches", "goals_for", "goals_against"})
    EXPECT_TRUE(j["ball"].contains(key)) << key;
  EXPECT_TRUE(j["crashed_processes"].empty()) << j["crashed_processes"].dump();
  EXPECT_NEAR(j["sim_s"].get<double>(), 12.0, 0.02);
  ASSERT_EQ(j["robots"].size(), 2u);
  double walked_m = 0.0;
  for (const auto& robot : j["robots"]) {
    for (const char* key :
         {"id", "falls", "localization_rmse_m", "distance_m", "ball_known_rate", "ball_rmse_m"})
      EXPECT_TRUE(robot.contains(key)) << key;
    EXPECT_GT(robot["poses_paired"].get<int>(), 0) << robot.dump();
    walked_m = std::max(walked_m, robot["distance_m"].get<double>());
  }
  EXPECT_GT(walked_m, 0.05) << j.dump(2);

  // --plots: the paths, the estimates beside the truth, and the roles of every team cycle.
  for (const char* name : {"paths.png", "poses.csv", "roles.png", "roles.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "plots" / name)) << name;
  std::istringstream roles(test::read_text(dir / "plots" / "roles.csv"));
  std::string line;
  std::getline(roles, line);
  EXPECT_EQ(line, "time_s,state,role_1,role_2");
  int cycles = 0, playing_leaders = 0;
  while (std::getline(roles, line)) {
    ++cycles;
    line += ',';
    if (line.find(",playing,") != std::string::npos && line.find(",Leader,") != std::string::npos)
      ++playing_leaders;
  }
  EXPECT_EQ(cycles, j["team"]["team_cycles"].get<int>());
  EXPECT_GT(playing_leaders, 0);
}

// One robot: the station's session against the rig's robot with the world's robot's hidden
// parameters, accepted; the judge's camera error (believed orientation against the true one; 0.03
// to 0.12 deg measured) well under the hidden corrections' range (2 deg); the match's naoloop-sensing
// stored the offsets it was given on the offsets topic, the station's. --record: the file holds the
// station's session (samples, the offsets) and the match (poses, camera images).
TEST(SimMatch, TheStationCalibratesTheRobotBeforeKickOffAndTheRobotPlaysOnItsOffsets) {
  const auto dir = test::fresh_dir("sim-match-station");
  const std::string json = (dir / "match.json").string();
  const std::string recording = (dir / "match.mcap").string();
  std::string output;
  const int status = test::run({kBin + "/naoloop", "sim-match", "--robots", "1", "--seconds", "10", "--seed",
                                "5", "--calibration", "station", "--domain", std::to_string(kStationDomain),
                                "--lola-dir", (dir / "lola").string(), "--json", json, "--record", recording},
                               &output);
  ASSERT_EQ(status, 0) << output;
  const nlohmann::json j = test::read_json(json);
  ASSERT_FALSE(j.is_null()) << output;
  const auto& calibration = j["calibration"];
  EXPECT_EQ(calibration["mode"], "station");
  EXPECT_EQ(calibration["robots_accepted"], 1) << calibration.dump(2);
  EXPECT_GT(calibration["seconds"].get<double>(), 0.0);
  ASSERT_EQ(calibration["robots"].size(), 1u);
  const auto& robot = calibration["robots"][0];
  EXPECT_EQ(robot["id"], "nao-1");
  EXPECT_TRUE(robot["accepted"].get<bool>()) << robot.dump(2);
  EXPECT_EQ(robot["samples"], 18);  // the dense pose set
  EXPECT_LT(robot["camera_error_deg"].get<double>(), 0.3) << robot.dump(2);
  EXPECT_DOUBLE_EQ(robot["seconds"].get<double>(), calibration["seconds"].get<double>());
  EXPECT_TRUE(j["crashed_processes"].empty()) << j["crashed_processes"].dump();
  // The match's own sensing service applied the station's offsets (it stores what it applies).
  const std::string stored = test::read_text(dir / "lola" / "nao-1" / "offsets.yaml");
  EXPECT_NE(stored.find("station_id: sim-match-station"), std::string::npos) << stored;
  EXPECT_NE(stored.find("version: 1"), std::string::npos) << stored;
  ASSERT_EQ(j["robots"].size(), 1u);
  EXPECT_GT(j["robots"][0]["poses_paired"].get<int>(), 0) << j["robots"][0].dump();

  EXPECT_EQ(j["recording"]["file"], recording);
  EXPECT_TRUE(j["recording"]["finished"].get<bool>());
  const recording::McapReader file(recording);
  EXPECT_TRUE(file.verify().ok());
  std::map<std::string, int> messages;
  file.for_each_message({}, [&](const recording::MessageView& m) { ++messages[m.channel->topic]; });
  EXPECT_EQ(messages["naoloop/calibration_sample"], 18);
  EXPECT_GE(messages["naoloop/calibration_offsets"], 1);
  EXPECT_GT(messages["naoloop/robot_pose"], 0);
  EXPECT_GT(messages["naoloop/camera_image"], 0);
}

TEST(SimMatch, RefusesWhatItDoesNotSimulateYet) {
  std::string output;
  EXPECT_EQ(test::run({kBin + "/naoloop", "sim-match", "--calibration", "rig"}, &output), 2);
  EXPECT_NE(output.find("--calibration"), std::string::npos) << output;
  EXPECT_EQ(test::run({kBin + "/naoloop", "sim-match", "--opponents", "running"}, &output), 2);
  EXPECT_NE(output.find("--opponents"), std::string::npos) << output;
  EXPECT_EQ(test::run({kBin + "/naoloop", "sim-match", "--robots", "9"}, &output), 2);
  EXPECT_EQ(test::run({kBin + "/naoloop", "sim-match", "--calibration-approach-deg", "0"}, &output), 2);
  EXPECT_NE(output.find("--calibration station"), std::string::npos) << output;
  EXPECT_EQ(test::run({kBin + "/naoloop", "sim-match", "--record", "/no/such/directory/match.mcap"}, &output),
            2);
  EXPECT_NE(output.find("--record"), std::string::npos) << output;
}

// Walking opponents are taken (no DDS: the run stops at the next check of the options, the
// approach without the station, which comes after the opponents').
TEST(SimMatch, AcceptsWalkingOpponents) {
  std::string output;
  ASSERT_EQ(test::run({kBin + "/naoloop", "sim-match", "--help"}, &output), 0) << output;
  EXPECT_NE(output.find("walking"), std::string::npos) << output;
  EXPECT_EQ(output.find("not yet"), std::string::npos) << output;
  EXPECT_EQ(
      test::run({kBin + "/naoloop", "sim-match", "--opponents", "walking", "--calibration-approach-deg", "1"},
                &output),
      2);
  EXPECT_NE(output.find("--calibration-approach-deg"), std::string::npos) << output;
  EXPECT_EQ(output.find("--opponents"), std::string::npos) << output;
}

}  // namespace
}  // namespace naoloop
