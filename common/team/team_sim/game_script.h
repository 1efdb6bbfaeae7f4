// The GameController of the team simulation: a scripted sequence of game states (initial, ready,
// set, playing with the kick-off for either team, finished), penalties and falls at scripted times,
// and goals (scored in the world or scripted), which start a new ready/set/playing for the team
// that conceded.
#pragma once

#include <vector>

#include "team/core/team_state.h"

namespace naoloop::team_sim {

enum class GameEventKind {
  kState,    // the game state becomes `state`; `our_kickoff` names the kicking team of ready/set/playing
  kPenalty,  // `player` (of `opponent` side) is penalised for `duration_s` (removed to the side line)
  kFall,     // `player` falls and lies for `duration_s`
  kGoal,     // a goal in PLAYING by our team (`opponent` false) or theirs, as if the world scored it
};

struct GameEvent {
  double time_s = 0.0;
  GameEventKind kind = GameEventKind::kState;
  team::GameState state = team::GameState::kInitial;
  bool our_kickoff = true;
  int player = 0;         // 1..5
  bool opponent = false;  // the opponents' player (penalties, falls)
  double duration_s = 0.0;
};

struct GameScript {
  double duration_s = 120.0;      // the run ends here
  std::vector<GameEvent> events;  // sorted by time
  double ready_s = 20.0;          // a goal's ready phase lasts this long, then set_s of SET
  double set_s = 5.0;
  bool first_half = false;  // what the packets say (false: the run is the whole game)
};

// Initial (2 s), ready (20 s) and set (5 s) for our kick-off, playing from kFirstKickoff_s; then, at
// fractions f of the time T after that kick-off (at kFirstKickoff_s + f T): a fall of player 4 at
// 0.2 (6 s), a penalty of player 3 at 0.3 (30 s) and of the opponents' player 2 at 0.35 (30 s),
// ready (20 s) / set (5 s) / playing for their kick-off at 0.5, a penalty of player 1 (the keeper)
// at 0.75 (20 s). The run ends at duration_s (use 100 s or more: shorter runs crowd the events).
inline constexpr double kFirstKickoff_s = 27.0;
GameScript default_script(double duration_s);

// One half as the GameController plays it, at fractions f of its length T (seconds):
//   INITIAL at 0, READY (our kick-off) at 0.02, SET at 0.07, PLAYING at 0.09;
//   player 3 penalised at 0.25 for 0.075 T (45 s of a 600 s half: the SPL penalty), back at 0.325;
//   a goal by us at 0.5: READY for 0.05 T, SET for 0.02 T, PLAYING with their kick-off;
//   FINISHED at 0.98 (the packets go on until T). first_half true. T >= 10 s.
GameScript half_script(double duration_s);

// The state of the game at a time, advanced cycle by cycle.
class GameControllerModel {
 public:
  explicit GameControllerModel(GameScript script);
  // Advances to time_s (>= the previous). `goal_for_us` / `goal_for_them`: a goal was scored this
  // cycle (in PLAYING): ready/set/playing follow with the kick-off for the team that conceded.
  void advance(double time_s, bool goal_for_us, bool goal_for_them);
  team::GameInfo info() const;
  // The referee's call now: `player` penalised for duration_s from the current time (a robot that
  // lies and does not get up is taken off, SPL's request for pick-up). Out-of-range players: nothing.
  void penalise(int player, bool opponent, double duration_s);
  // Penalised / fallen by the script (index 1..5; [0] unused).
  bool penalised(int player, bool opponent) const;
  bool fallen(int player, bool opponent) const;
  // Whole seconds until a penalised player returns (0 when not penalised), as TeamInfo tells it.
  int secs_till_unpenalised(int player, bool opponent) const;
  // Goals so far: [0] ours, [1] theirs.
  int score(bool opponent) const { return score_[opponent ? 1 : 0]; }
  // The goalkeeper the GameController names (RoboCupGameControlData v18 TeamInfo::goalkeeper) for our
  // team: player 1, or while it is penalised the lowest-numbered player not penalised (the team
  // names a substitute keeper; player 1 again when it returns); 0 when all are penalised.
  int goalkeeper() const;
  // True in the cycle the game state or the kicking team changed.
  bool state_changed() const { return state_changed_; }
  const GameScript& script() const { return script_; }

 private:
  void set_state(team::GameState state, bool our_kickoff, double time_s);
  void goal(bool for_us);

  GameScript script_;
  std::size_t next_event_ = 0;
  double time_s_ = 0.0;
  team::GameInfo info_;
  double playing_since_s_ = 0.0;
  double goal_ready_until_s_ = -1.0;  // a goal's ready phase, then SET until goal_set_until_s_
  double goal_set_until_s_ = -1.0;
  bool state_changed_ = false;
  double penalised_until_s_[2][6] = {};
  double fallen_until_s_[2][6] = {};
  int score_[2] = {0, 0};
};

}  // namespace naoloop::team_sim
