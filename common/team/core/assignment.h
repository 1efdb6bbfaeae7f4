// One robot's decision for the whole team.
#pragma once

#include <array>
#include <cstdint>

#include "team/core/team_state.h"

namespace naoloop::team {

struct Assignment {
  // Index 1..5 used (index 0 unused, kNone); kNone for robots out of play.
  std::array<Role, 6> role_of_player{Role::kNone, Role::kNone, Role::kNone,
                                     Role::kNone, Role::kNone, Role::kNone};
  // Where each player should go (the ball roles: a point relative to the assigner's team ball).
  std::array<Pose2, 6> target_of_player{};
  // The formation task each player holds (its index in the situation's task list, -1 for none): tells
  // two posts with the same role apart.
  std::array<int, 6> task_of_player{-1, -1, -1, -1, -1, -1};

  // FNV-1a over role_of_player and task_of_player (players 1..5). The targets are not part of it:
  // they follow each robot's own ball and pose estimates, which differ between robots that agree on
  // who does what. Equal assignments, equal hashes.
  std::uint32_t hash() const;
  // True when both give every player the same role and task (what hash() summarises).
  bool same_tasks(const Assignment& other) const;
};

}  // namespace naoloop::team
