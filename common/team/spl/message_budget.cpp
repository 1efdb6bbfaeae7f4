#include "team/spl/message_budget.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace naoloop::spl {

MessageBudget::MessageBudget(int team_size, int reserve) : team_size_(team_size), reserve_(reserve) {
  if (team_size < 1 || team_size > 20)
    throw std::invalid_argument("message budget: team size must be 1..20, got " + std::to_string(team_size));
  if (reserve < 0) throw std::invalid_argument("message budget: reserve must not be negative");
}

void MessageBudget::update(int remaining, double game_secs_left) {
  known_ = true;
  remaining_ = std::max(0, remaining);
  game_secs_left_ = std::max(0.0, game_secs_left);
  sent_since_update_ = 0;
}

bool MessageBudget::allows_send() const {
  if (!known_) return true;
  const int share = std::max(0, remaining_ - reserve_) / team_size_;
  return sent_since_update_ + 1 <= share;
}

double MessageBudget::pace_interval_s() const {
  if (!known_) return 0.0;
  const int spendable = remaining_ - reserve_;
  if (spendable <= 0) return std::numeric_limits<double>::infinity();
  return team_size_ * std::max(1.0, game_secs_left_) / spendable;
}

}  // namespace naoloop::spl
