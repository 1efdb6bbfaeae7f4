// The tasks a robot can hold (the report's Table 2.1 plus the formation's other posts), the game
// states the assignment distinguishes, and the assignment methods.
#pragma once

#include <string>

namespace naoloop::team {

// A post is a point of the formation (GoalKeeper, Defender, Halfback, Forward, Palang); a role is a
// place relative to the ball computed each cycle (Leader, Leader2, Supporter). kNone: out of play.
enum class Role {
  kGoalKeeper,
  kDefender,
  kLeader,
  kLeader2,
  kSupporter,
  kPalang,
  kHalfback,
  kForward,
  kNone
};
inline constexpr int kNumRoles = 9;

// "GoalKeeper", "Defender", "Leader", "Leader2", "Supporter", "Palang", "Halfback", "Forward", "None".
const char* role_name(Role role);
// The inverse of role_name; false for an unknown name.
bool role_from_name(const std::string& name, Role* role);
// True for the roles placed relative to the ball (Leader, Leader2, Supporter).
bool is_ball_role(Role role);

enum class GameState { kInitial, kReady, kSet, kPlaying, kFinished };
const char* game_state_name(GameState state);  // "initial", "ready", "set", "playing", "finished"

// kPostsRoles: roles by time to the ball, posts by MacAlpine's lexicographic min-max matching.
// kAuction: every task in a fixed global order goes to the lowest bidder still free.
// kClaims: the Leader as a claim, the posts from one authority's epoch (common/team/claims; not a
// TaskAssigner method).
enum class AssignmentMethod { kPostsRoles, kAuction, kClaims };
const char* method_name(AssignmentMethod method);  // "posts_roles", "auction", "claims"
// The inverse of method_name; false for an unknown name.
bool method_from_name(const std::string& name, AssignmentMethod* method);

}  // namespace naoloop::team
