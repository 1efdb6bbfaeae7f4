// The latest message of every player 1..5 and when it arrived, for any team message with `player`
// and a uint16 `sequence`. A message whose sequence is not newer (in the wrapping uint16 sense) than
// the one held, while the held one is fresh, is stale and refused; a sender silent for
// restart_after_s may start again from any sequence (it restarted). The SPL teammate table
// (teammate_table.h) and the claims protocol's (claims/claims_table.h) keep their messages in it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "team/core/team_state.h"

namespace naoloop::spl {

template <typename Message>
class LatestPerPlayer {
 public:
  explicit LatestPerPlayer(double restart_after_s) : restart_after_s_(restart_after_s) {}

  // False (stale, or a player outside 1..5) if not kept.
  bool receive(const Message& message, double now_s) {
    if (message.player < 1 || message.player > team::kMaxPlayers) return false;
    Held& h = held_[static_cast<std::size_t>(message.player)];
    if (h.message && now_s - h.received_s < restart_after_s_) {
      const auto ahead =
          static_cast<std::int16_t>(static_cast<std::uint16_t>(message.sequence - h.message->sequence));
      if (ahead <= 0) return false;
    }
    h.message = message;
    h.received_s = now_s;
    return true;
  }
  const std::optional<Message>& held(int player) const {
    return held_[static_cast<std::size_t>(player)].message;
  }
  double received_s(int player) const { return held_[static_cast<std::size_t>(player)].received_s; }
  // Players (other than `except`, 0: none) heard within age_s of now_s.
  int heard_within(double now_s, double age_s, int except = 0) const {
    int n = 0;
    for (int p = 1; p <= team::kMaxPlayers; ++p) {
      if (p != except && held(p) && now_s - received_s(p) <= age_s) ++n;
    }
    return n;
  }

 private:
  struct Held {
    std::optional<Message> message;
    double received_s = 0.0;
  };
  double restart_after_s_;
  std::array<Held, 6> held_{};
};

}  // namespace naoloop::spl
