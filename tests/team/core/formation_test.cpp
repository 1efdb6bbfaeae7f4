// The formation file: the shipped file is the built-in formation, and bad files are refused with
// the file and the field named.
#include "team/core/formation.h"

#include <gtest/gtest.h>

#include <string>

#include "platform/util/input_error.h"

namespace naoloop::team {
namespace {

const std::string kSituations = R"(
situations:
  ready_our_kickoff: [{role: Leader}, {role: Palang, x_m: -0.5, y_m: -2.6}]
  ready_their_kickoff: [{role: Leader}]
  playing: [{role: Leader}, {role: Supporter}]
  playing_our_kickoff: [{role: Leader}]
)";

std::string error_of(const std::string& text) {
  try {
    parse_formation(text, "formation.yaml");
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Formation, TheShippedFileIsTheBuiltInFormation) {
  const Formation file = load_formation(std::string(NAOLOOP_SOURCE_DIR) + "/config/team/formation.yaml");
  const Formation built_in = default_formation();
  EXPECT_DOUBLE_EQ(file.field.length_m, 9.0);
  EXPECT_DOUBLE_EQ(file.field.width_m, 6.0);
  EXPECT_DOUBLE_EQ(file.travel.max_speed_mps, 0.22);
  EXPECT_DOUBLE_EQ(file.travel.turn_speed_rad_s, 0.25);
  EXPECT_DOUBLE_EQ(file.teammate_timeout_s, built_in.teammate_timeout_s);
  EXPECT_DOUBLE_EQ(file.palang_duration_s, 15.0);
  EXPECT_DOUBLE_EQ(file.hysteresis.leader_bonus_s, built_in.hysteresis.leader_bonus_s);
  EXPECT_DOUBLE_EQ(file.leader2.ball_x_below_m, -1.5);
  for (int s = 0; s < kNumSituations; ++s) {
    const auto& a = file.situations[s];
    const auto& b = built_in.situations[s];
    ASSERT_EQ(a.size(), b.size()) << situation_name(static_cast<Situation>(s));
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].role, b[i].role);
      EXPECT_DOUBLE_EQ(a[i].x_m, b[i].x_m);
      EXPECT_DOUBLE_EQ(a[i].y_m, b[i].y_m);
      EXPECT_DOUBLE_EQ(a[i].follow_ball_x, b[i].follow_ball_x);
      EXPECT_DOUBLE_EQ(a[i].min_x_m, b[i].min_x_m);
    }
  }
}

TEST(Formation, PalangIsNearTheSideLineInReadyAndInTheOpponentHalfWhenPlaying) {
  const Formation f = default_formation();
  auto find = [&](Situation s) {
    for (const TaskSpec& t : f.tasks(s)) {
      if (t.role == Role::kPalang) return t;
    }
    return TaskSpec{};
  };
  EXPECT_GT(std::abs(find(Situation::kReadyOurKickoff).y_m), f.field.half_width_m() - 0.5);
  EXPECT_LT(find(Situation::kReadyOurKickoff).x_m, 0.0);
  EXPECT_GT(find(Situation::kPlayingOurKickoff).x_m, 0.0);
}

TEST(Formation, AMinimalFileReads) {
  const Formation f = parse_formation(kSituations, "formation.yaml");
  EXPECT_EQ(f.tasks(Situation::kPlaying).size(), 2u);
  EXPECT_EQ(f.tasks(Situation::kPlaying)[1].role, Role::kSupporter);
}

TEST(Formation, BadFilesNameTheField) {
  EXPECT_NE(error_of(kSituations + "colour: red\n").find("colour"), std::string::npos);
  EXPECT_NE(error_of("travel: {max_speed_mps: -1}\n" + kSituations).find("travel.max_speed_mps"),
            std::string::npos);
  // A post outside the 9 x 6 m field.
  const std::string outside = R"(
situations:
  ready_our_kickoff: [{role: Leader}, {role: Defender, x_m: -5.0, y_m: 0}]
  ready_their_kickoff: [{role: Leader}]
  playing: [{role: Leader}]
  playing_our_kickoff: [{role: Leader}]
)";
  EXPECT_NE(error_of(outside).find("ready_our_kickoff[1].x_m"), std::string::npos);
  // The Leader must come first, once.
  const std::string late_leader = R"(
situations:
  ready_our_kickoff: [{role: Defender, x_m: -3, y_m: 0}, {role: Leader}]
  ready_their_kickoff: [{role: Leader}]
  playing: [{role: Leader}]
  playing_our_kickoff: [{role: Leader}]
)";
  EXPECT_NE(error_of(late_leader).find("ready_our_kickoff[0].role"), std::string::npos);
  // The keeper is player 1, never a listed task; Leader2 is added by its rule.
  std::string keeper = kSituations;
  keeper.replace(keeper.find("{role: Supporter}"), 17, "{role: GoalKeeper}");
  EXPECT_NE(error_of(keeper).find("playing[1].role"), std::string::npos);
  std::string leader2 = kSituations;
  leader2.replace(leader2.find("{role: Supporter}"), 17, "{role: Leader2}");
  EXPECT_NE(error_of(leader2).find("playing[1].role"), std::string::npos);
  // At most four field tasks.
  const std::string five = R"(
situations:
  ready_our_kickoff: [{role: Leader}]
  ready_their_kickoff: [{role: Leader}]
  playing: [{role: Leader}, {role: Supporter}, {role: Supporter}, {role: Supporter}, {role: Supporter}]
  playing_our_kickoff: [{role: Leader}]
)";
  EXPECT_NE(error_of(five).find("playing"), std::string::npos);
  // A missing situation.
  EXPECT_NE(error_of("situations: {playing: [{role: Leader}]}\n").find("ready_our_kickoff"),
            std::string::npos);
  // min above max.
  std::string bounds = kSituations;
  bounds.replace(bounds.find("{role: Palang, x_m: -0.5, y_m: -2.6}"), 36,
                 "{role: Palang, x_m: -0.5, y_m: -2.6, min_x_m: 1, max_x_m: -1}");
  EXPECT_NE(error_of(bounds).find("min_x_m"), std::string::npos);
}

TEST(Formation, AMissingFileIsAnInputError) {
  EXPECT_THROW(load_formation("/nonexistent/formation.yaml"), util::InputError);
}

}  // namespace
}  // namespace naoloop::team
