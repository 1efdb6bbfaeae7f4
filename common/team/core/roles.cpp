#include "team/core/roles.h"

#include <array>

namespace naoloop::team {
namespace {

constexpr std::array<const char*, kNumRoles> kRoleNames = {
    "GoalKeeper", "Defender", "Leader", "Leader2", "Supporter", "Palang", "Halfback", "Forward", "None"};

}  // namespace

const char* role_name(Role role) {
  const int i = static_cast<int>(role);
  return i >= 0 && i < kNumRoles ? kRoleNames[i] : "None";
}

bool role_from_name(const std::string& name, Role* role) {
  for (int i = 0; i < kNumRoles; ++i) {
    if (name == kRoleNames[i]) {
      *role = static_cast<Role>(i);
      return true;
    }
  }
  return false;
}

bool is_ball_role(Role role) {
  return role == Role::kLeader || role == Role::kLeader2 || role == Role::kSupporter;
}

const char* game_state_name(GameState state) {
  switch (state) {
    case GameState::kInitial:
      return "initial";
    case GameState::kReady:
      return "ready";
    case GameState::kSet:
      return "set";
    case GameState::kPlaying:
      return "playing";
    case GameState::kFinished:
      return "finished";
  }
  return "initial";
}

const char* method_name(AssignmentMethod method) {
  switch (method) {
    case AssignmentMethod::kAuction:
      return "auction";
    case AssignmentMethod::kClaims:
      return "claims";
    case AssignmentMethod::kPostsRoles:
      break;
  }
  return "posts_roles";
}

bool method_from_name(const std::string& name, AssignmentMethod* method) {
  if (name == "posts_roles") {
    *method = AssignmentMethod::kPostsRoles;
  } else if (name == "auction") {
    *method = AssignmentMethod::kAuction;
  } else if (name == "claims") {
    *method = AssignmentMethod::kClaims;
  } else {
    return false;
  }
  return true;
}

}  // namespace naoloop::team
