#include "team/core/assignment.h"

namespace naoloop::team {
namespace {

constexpr std::uint32_t kFnvOffset = 2166136261u;
constexpr std::uint32_t kFnvPrime = 16777619u;

void mix(std::uint32_t* h, std::uint32_t byte) {
  *h ^= byte & 0xffu;
  *h *= kFnvPrime;
}

}  // namespace

std::uint32_t Assignment::hash() const {
  std::uint32_t h = kFnvOffset;
  for (int p = 1; p <= kMaxPlayers; ++p) {
    mix(&h, static_cast<std::uint32_t>(role_of_player[p]));
    mix(&h, static_cast<std::uint32_t>(task_of_player[p] + 1));
  }
  return h;
}

bool Assignment::same_tasks(const Assignment& other) const {
  for (int p = 1; p <= kMaxPlayers; ++p) {
    if (role_of_player[p] != other.role_of_player[p] || task_of_player[p] != other.task_of_player[p]) {
      return false;
    }
  }
  return true;
}

}  // namespace naoloop::team
