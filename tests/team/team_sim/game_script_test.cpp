// The GameController model: the scripted sequence, penalties, falls and goals.
#include "team/team_sim/game_script.h"

#include <gtest/gtest.h>

namespace naoloop::team_sim {
namespace {

using team::GameState;

TEST(GameController, FollowsTheDefaultSequence) {
  GameControllerModel gc(default_script(200.0));
  EXPECT_EQ(gc.info().state, GameState::kInitial);
  gc.advance(2.0, false, false);
  EXPECT_EQ(gc.info().state, GameState::kReady);
  EXPECT_TRUE(gc.info().our_kickoff);
  EXPECT_TRUE(gc.state_changed());
  gc.advance(22.5, false, false);
  EXPECT_EQ(gc.info().state, GameState::kSet);
  gc.advance(30.0, false, false);
  EXPECT_EQ(gc.info().state, GameState::kPlaying);
  EXPECT_NEAR(gc.info().secs_since_playing, 3.0, 1e-9);
  const auto at = [](double f) { return kFirstKickoff_s + f * (200.0 - kFirstKickoff_s); };
  gc.advance(at(0.2) + 1, false, false);
  EXPECT_TRUE(gc.fallen(4, false));
  gc.advance(at(0.3) + 1, false, false);
  EXPECT_FALSE(gc.fallen(4, false));
  EXPECT_TRUE(gc.penalised(3, false));
  gc.advance(at(0.35) + 1, false, false);
  EXPECT_TRUE(gc.penalised(2, true));
  gc.advance(at(0.5) + 1, false, false);
  EXPECT_EQ(gc.info().state, GameState::kReady);
  EXPECT_FALSE(gc.info().our_kickoff);
  gc.advance(at(0.5) + 26, false, false);
  EXPECT_EQ(gc.info().state, GameState::kPlaying);
  EXPECT_FALSE(gc.penalised(3, false));
  gc.advance(at(0.75) + 1, false, false);
  EXPECT_EQ(gc.info().state, GameState::kPlaying);
  EXPECT_TRUE(gc.penalised(1, false));
}

TEST(GameController, AGoalGivesTheKickoffToTheTeamThatConceded) {
  GameScript script;
  script.duration_s = 100;
  script.events = {{0.0, GameEventKind::kState, GameState::kPlaying, true, 0, false, 0.0}};
  GameControllerModel gc(script);
  gc.advance(10.0, true, false);  // we scored
  EXPECT_EQ(gc.info().state, GameState::kReady);
  EXPECT_FALSE(gc.info().our_kickoff);
  gc.advance(10.0 + script.ready_s + 0.1, false, false);
  EXPECT_EQ(gc.info().state, GameState::kSet);
  gc.advance(10.0 + script.ready_s + script.set_s + 0.1, false, false);
  EXPECT_EQ(gc.info().state, GameState::kPlaying);
  EXPECT_FALSE(gc.info().our_kickoff);
}

}  // namespace
}  // namespace naoloop::team_sim
