// What a robot knows of the game from the GameController alone (the last packet it received): the
// game state and kick-off, who is in play (not penalised), who is the goalkeeper (RoboCupGameControlData
// v18 TeamInfo::goalkeeper), the team's remaining message budget and the game's seconds left.
// Membership and the keeper are the GameController's word, never a silence timeout: every robot that
// heard the same packet knows the same team.
#pragma once

#include <array>

#include "team/core/team_state.h"
#include "team/spl/game_control_data.h"

namespace naoloop::claims {

class GameControllerView {
 public:
  explicit GameControllerView(int our_team = 1, int players = team::kMaxPlayers)
      : our_team_(our_team), players_(players) {}

  // One accepted packet, received at now_s.
  void update(const spl::GameControlData& data, double now_s);

  bool known() const { return known_; }
  // The game as common/team/core sees it; secs_since_playing counted from this robot's first packet
  // in PLAYING (kStandby counts as INITIAL).
  team::GameInfo game(double now_s) const;
  // Player p (1..players) is in play: not penalised (and the GameController has been heard).
  bool in_play(int player) const;
  // The goalkeeper when in play, else 0.
  int keeper() const;
  // The lowest-numbered player in play (the posts' authority), 0 if none.
  int lowest_in_play() const;
  int budget_remaining() const { return budget_remaining_; }
  // Seconds left in the game (both halves) as of now_s.
  double game_secs_left(double now_s) const;
  double received_s() const { return received_s_; }

 private:
  int our_team_, players_;
  bool known_ = false;
  team::GameState state_ = team::GameState::kInitial;
  bool our_kickoff_ = false;
  bool set_play_ = false;
  double playing_since_s_ = 0.0;
  std::array<bool, 6> penalised_{};
  int goalkeeper_ = 0;
  int budget_remaining_ = 0;
  double secs_left_ = 0.0;
  double received_s_ = 0.0;
};

}  // namespace naoloop::claims
