// The team's message budget: how many team messages the team may still send in this game, as the
// GameController announces it (TeamInfo::messageBudget), and this robot's share of it.
//
// The GameController counts every message of the team and sends the remaining budget twice a
// second; messages in flight since then are unknown. So between two GameController packets a
// robot sends at most its share, floor((remaining - reserve) / team_size): the team as a whole
// then never sends more than the GameController last allowed, whatever its members do.
// The pace that lasts the game is one message per team_size * secs_left / (remaining - reserve)
// seconds per robot (send_policy.h spends it).
#pragma once

namespace naoloop::spl {

// The team's messages for a whole game (both halves), as the GameController's champions cup
// parameters give it.
inline constexpr int kMessageBudgetPerGame = 1200;

class MessageBudget {
 public:
  // team_size: robots sharing the budget (1..20); reserve: messages kept back for the end.
  explicit MessageBudget(int team_size, int reserve = 0);

  // From each accepted GameController packet: the team's remaining budget and the seconds left in
  // the game (both halves).
  void update(int remaining, double game_secs_left);
  // Whether a GameController has been heard (without one there is no budget to respect).
  bool known() const { return known_; }
  // One more message now stays within this robot's share of the last announced budget.
  bool allows_send() const;
  // Counts one message sent.
  void on_sent() { ++sent_since_update_; }

  int remaining() const { return remaining_; }
  int sent_since_update() const { return sent_since_update_; }
  // Seconds between this robot's messages for the budget to last the game (0 if unknown).
  double pace_interval_s() const;

 private:
  int team_size_;
  int reserve_;
  bool known_ = false;
  int remaining_ = 0;
  double game_secs_left_ = 0.0;
  int sent_since_update_ = 0;
};

}  // namespace naoloop::spl
