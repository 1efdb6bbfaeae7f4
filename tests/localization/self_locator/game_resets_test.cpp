// The GameController's resets of the localization: the initial touchline poses in INITIAL, the
// re-entry poses when the player's penalty ends, nothing else.
#include "localization/self_locator/game_resets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace naoloop::self_locator {
namespace {

GameView view(GamePhase phase, bool penalised = false) { return {phase, penalised}; }

TEST(GameResets, TheFirstInitialPacketAndEveryReturnToInitialPlaceTheRobotAtItsStart) {
  GameResets resets;
  EXPECT_EQ(resets.on_packet(view(GamePhase::kInitial)), Reset::kInitial);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kInitial)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kReady)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kSet)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kPlaying)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kFinished)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kInitial)), Reset::kInitial);  // the second half
}

TEST(GameResets, APenaltyThatEndsPutsTheRobotAtTheReentryPoses) {
  GameResets resets;
  EXPECT_EQ(resets.on_packet(view(GamePhase::kPlaying)), std::nullopt);  // joined mid-game: no reset
  EXPECT_EQ(resets.on_packet(view(GamePhase::kPlaying, true)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kPlaying, true)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kPlaying, false)), Reset::kPenaltyReentry);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kPlaying, false)), std::nullopt);
  // A penalty lifted while the game goes back to INITIAL: the initial poses, not the re-entry.
  EXPECT_EQ(resets.on_packet(view(GamePhase::kSet, true)), std::nullopt);
  EXPECT_EQ(resets.on_packet(view(GamePhase::kInitial, false)), Reset::kInitial);
}

TEST(GameResets, ThePlayersStartOnBothTouchlinesOfOurHalfFacingTheField) {
  const field::FieldDimensions field;
  double last_x_m = -1e9;
  for (int player = 1; player <= 5; ++player) {
    const auto poses = initial_touchline_poses(field, player);
    ASSERT_EQ(poses.size(), 2u);
    for (const auto& p : poses) {
      EXPECT_LT(p.x_m, 0.0);                                                          // our half
      EXPECT_DOUBLE_EQ(std::abs(p.y_m), field.width_m / 2);                           // on a touchline
      EXPECT_NEAR(p.theta_rad, p.y_m > 0 ? -field::kPi / 2 : field::kPi / 2, 1e-12);  // into the field
    }
    EXPECT_DOUBLE_EQ(poses[0].x_m, poses[1].x_m);
    EXPECT_GT(poses[0].x_m, last_x_m);  // the keeper nearest its goal
    last_x_m = poses[0].x_m;
  }
  EXPECT_THROW(initial_touchline_poses(field, 0), std::invalid_argument);
  EXPECT_THROW(initial_touchline_poses(field, 6), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::self_locator
