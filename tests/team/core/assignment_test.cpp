// The assignment's hash: what sync checks compare.
#include "team/core/assignment.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "team/core/task_assigner.h"

namespace naoloop::team {
namespace {

Assignment sample() {
  Assignment a;
  a.role_of_player = {Role::kNone,     Role::kGoalKeeper, Role::kLeader,
                      Role::kDefender, Role::kSupporter,  Role::kNone};
  a.task_of_player = {-1, -1, 0, 1, 2, -1};
  return a;
}

TEST(Assignment, EqualTasksGiveEqualHashesWhateverTheTargets) {
  Assignment a = sample(), b = sample();
  b.target_of_player[2] = {1.0, 2.0, 0.5};
  EXPECT_TRUE(a.same_tasks(b));
  EXPECT_EQ(a.hash(), b.hash());
}

TEST(Assignment, SwappedRolesChangeTheHash) {
  Assignment a = sample(), b = sample();
  std::swap(b.role_of_player[2], b.role_of_player[3]);
  std::swap(b.task_of_player[2], b.task_of_player[3]);
  EXPECT_FALSE(a.same_tasks(b));
  EXPECT_NE(a.hash(), b.hash());
}

TEST(Assignment, TheSameRoleOnAnotherPostChangesTheHash) {
  Assignment a = sample(), b = sample();
  b.task_of_player[4] = 3;
  EXPECT_NE(a.hash(), b.hash());
}

TEST(Roles, NamesAreTheReportsAndRoundTrip) {
  EXPECT_STREQ(role_name(Role::kGoalKeeper), "GoalKeeper");
  EXPECT_STREQ(role_name(Role::kPalang), "Palang");
  EXPECT_STREQ(role_name(Role::kLeader2), "Leader2");
  for (int i = 0; i < kNumRoles; ++i) {
    Role r = Role::kNone;
    ASSERT_TRUE(role_from_name(role_name(static_cast<Role>(i)), &r));
    EXPECT_EQ(static_cast<int>(r), i);
  }
  Role r;
  EXPECT_FALSE(role_from_name("Striker", &r));
  AssignmentMethod m;
  EXPECT_TRUE(method_from_name("auction", &m));
  EXPECT_EQ(m, AssignmentMethod::kAuction);
  EXPECT_FALSE(method_from_name("random", &m));
  EXPECT_TRUE(method_from_name("claims", &m));
  EXPECT_EQ(m, AssignmentMethod::kClaims);
  EXPECT_STREQ(method_name(AssignmentMethod::kClaims), "claims");
}

TEST(Roles, ClaimsIsNotATaskAssignerMethod) {
  EXPECT_THROW(TaskAssigner(default_formation(), AssignmentMethod::kClaims, 2), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::team
