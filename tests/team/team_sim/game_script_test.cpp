// The GameController model: the scripted sequence, penalties, falls and goals.
#include "team/team_sim/game_script.h"

#include <gtest/gtest.h>

#include <tuple>
#include <vector>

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

// The half, stepped as the GameController sends it (every 0.5 s): each change of state, kick-off,
// player 3's penalty or the score, at its time.
TEST(GameController, TheHalfScriptPlaysPenaltyGoalAndBothKickoffs) {
  GameControllerModel gc(half_script(600.0));
  using Step =
      std::tuple<double, GameState, bool, bool, int>;  // time, state, our kick-off, 3 penalised, our score
  std::vector<Step> changes;
  for (int k = 0; k < 1200; ++k) {
    const double t = 0.5 * k;
    gc.advance(t, false, false);
    const Step now{t, gc.info().state, gc.info().our_kickoff, gc.penalised(3, false), gc.score(false)};
    if (changes.empty() || std::get<1>(changes.back()) != std::get<1>(now) ||
        std::get<2>(changes.back()) != std::get<2>(now) || std::get<3>(changes.back()) != std::get<3>(now) ||
        std::get<4>(changes.back()) != std::get<4>(now))
      changes.push_back(now);
  }
  const std::vector<Step> expected = {
      {0.0, GameState::kInitial, true, false, 0},    {12.0, GameState::kReady, true, false, 0},
      {42.0, GameState::kSet, true, false, 0},       {54.0, GameState::kPlaying, true, false, 0},
      {150.0, GameState::kPlaying, true, true, 0},   {195.0, GameState::kPlaying, true, false, 0},
      {300.0, GameState::kReady, false, false, 1},   {330.0, GameState::kSet, false, false, 1},
      {342.0, GameState::kPlaying, false, false, 1}, {588.0, GameState::kFinished, false, false, 1}};
  EXPECT_EQ(changes, expected);
  EXPECT_TRUE(gc.script().first_half);
}

TEST(GameController, TellsThePenalisedPlayerWhenItReturns) {
  GameControllerModel gc(half_script(600.0));
  gc.advance(150.0, false, false);
  EXPECT_EQ(gc.secs_till_unpenalised(3, false), 45);
  gc.advance(170.5, false, false);
  EXPECT_EQ(gc.secs_till_unpenalised(3, false), 25);
  EXPECT_EQ(gc.secs_till_unpenalised(2, false), 0);
}

TEST(GameController, TheRefereesCallPenalisesFromNowForItsDuration) {
  GameControllerModel gc(half_script(600.0));
  gc.advance(100.0, false, false);
  gc.penalise(2, false, 45.0);
  EXPECT_TRUE(gc.penalised(2, false));
  EXPECT_FALSE(gc.penalised(2, true));
  EXPECT_EQ(gc.secs_till_unpenalised(2, false), 45);
  gc.advance(144.9, false, false);
  EXPECT_TRUE(gc.penalised(2, false));
  gc.advance(145.1, false, false);
  EXPECT_FALSE(gc.penalised(2, false));
  gc.penalise(7, false, 45.0);  // no such player
  gc.penalise(4, false, 0.0);   // no time
  EXPECT_FALSE(gc.penalised(4, false));
}

}  // namespace
}  // namespace naoloop::team_sim
