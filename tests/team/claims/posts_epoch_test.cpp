// The posts epoch: resolve_roles gives the GameController's keeper the goal, the claim's holder the
// Leader, every other task at most once; the old Leader takes the new Leader's post; an epoch of
// another situation still yields a valid assignment; the authority's plan covers every task.
#include "team/claims/posts_epoch.h"

#include <gtest/gtest.h>

#include <map>

namespace naoloop::claims {
namespace {

using team::Role;
using team::Situation;

TeamFrame playing_frame(std::vector<int> field, int keeper, int leader) {
  TeamFrame f;
  f.situation = Situation::kPlaying;
  f.ready = false;
  f.field_players = std::move(field);
  f.keeper = keeper;
  f.leader = leader;
  f.ball_x_m = 0.5;
  f.ball_y_m = -0.3;
  return f;
}

// No role but kNone twice; returns the count of each.
std::map<Role, int> count_roles(const team::Assignment& a) {
  std::map<Role, int> n;
  for (int p = 1; p <= 5; ++p) ++n[a.role_of_player[static_cast<std::size_t>(p)]];
  return n;
}

std::array<team::TeammateState, 6> spread_team() {
  std::array<team::TeammateState, 6> s{};
  const double xs[6] = {0, -4.2, -2.8, 0.3, -1.1, 1.5};
  const double ys[6] = {0, 0, 0.4, -0.2, 0.9, -1.0};
  for (int p = 1; p <= 5; ++p) {
    s[static_cast<std::size_t>(p)].player = p;
    s[static_cast<std::size_t>(p)].pose = {xs[p], ys[p], 0.0};
  }
  return s;
}

TEST(PostsEpoch, NewerEpochWinsAcrossTheWrapEqualOnesTheLowerAuthority) {
  PostsEpoch a, b;
  a.authority = 2;
  a.epoch = 3;
  b.authority = 1;
  b.epoch = 65535;
  EXPECT_TRUE(epoch_newer(a, b));
  b.epoch = 3;
  EXPECT_TRUE(epoch_newer(b, a));
  EXPECT_FALSE(epoch_newer(PostsEpoch{}, a));
  EXPECT_TRUE(epoch_newer(a, PostsEpoch{}));
}

TEST(PostsEpoch, ThePlanCoversEveryTaskOnceWithTheGameControllersKeeper) {
  const team::Formation formation = team::default_formation();
  const TeamFrame f = playing_frame({1, 3, 4, 5}, 2, 3);  // the GameController names player 2 keeper
  const PostsEpoch plan = plan_posts(formation, f, false, spread_team(), PostsEpoch{});
  const team::Assignment a = resolve_roles(formation, f, PostsEpoch(plan));
  const auto n = count_roles(a);
  EXPECT_EQ(a.role_of_player[2], Role::kGoalKeeper);
  EXPECT_EQ(a.role_of_player[3], Role::kLeader);
  EXPECT_EQ(n.at(Role::kDefender), 1);
  EXPECT_EQ(n.at(Role::kSupporter), 1);
  EXPECT_EQ(n.at(Role::kForward), 1);
  EXPECT_EQ(n.count(Role::kNone), 0u);
}

TEST(PostsEpoch, TheOldLeaderTakesTheNewLeadersPost) {
  const team::Formation formation = team::default_formation();
  TeamFrame f = playing_frame({2, 3, 4, 5}, 1, 3);
  PostsEpoch e = plan_posts(formation, f, false, spread_team(), PostsEpoch{});
  e.authority = 1;
  const team::Assignment before = resolve_roles(formation, f, e);
  f.leader = 5;
  const team::Assignment after = resolve_roles(formation, f, e);
  EXPECT_EQ(after.role_of_player[5], Role::kLeader);
  EXPECT_EQ(after.role_of_player[3], before.role_of_player[5]);
  EXPECT_EQ(after.role_of_player[2], before.role_of_player[2]);
  EXPECT_EQ(after.role_of_player[4], before.role_of_player[4]);
}

TEST(PostsEpoch, AnEpochOfAnotherSituationStillGivesEachTaskOnce) {
  const team::Formation formation = team::default_formation();
  TeamFrame ready = playing_frame({2, 3, 4, 5}, 1, 4);
  ready.situation = Situation::kReadyOurKickoff;
  ready.ready = true;
  PostsEpoch e = plan_posts(formation, ready, false, spread_team(), PostsEpoch{});
  e.authority = 1;
  TeamFrame playing = playing_frame({2, 3, 4, 5}, 1, 4);
  playing.situation = Situation::kPlayingOurKickoff;
  const team::Assignment a = resolve_roles(formation, playing, e);
  const auto n = count_roles(a);
  EXPECT_EQ(n.at(Role::kLeader), 1);
  EXPECT_EQ(n.at(Role::kPalang), 1);
  EXPECT_EQ(n.at(Role::kDefender), 1);
  EXPECT_EQ(n.at(Role::kSupporter), 1);
  // The Defender keeps its role across the situations.
  for (int p = 2; p <= 5; ++p) {
    const team::Assignment r = resolve_roles(formation, ready, e);
    if (r.role_of_player[static_cast<std::size_t>(p)] == Role::kDefender) {
      EXPECT_EQ(a.role_of_player[static_cast<std::size_t>(p)], Role::kDefender) << p;
    }
  }
}

TEST(PostsEpoch, APenalisedPlayerFreesItsPostForTheOthers) {
  const team::Formation formation = team::default_formation();
  TeamFrame f = playing_frame({2, 3, 4, 5}, 1, 3);
  PostsEpoch e = plan_posts(formation, f, false, spread_team(), PostsEpoch{});
  e.authority = 1;
  for (int out = 2; out <= 5; ++out) {
    if (out == 3) continue;
    TeamFrame g = f;
    g.field_players.erase(std::find(g.field_players.begin(), g.field_players.end(), out));
    const auto n = count_roles(resolve_roles(formation, g, e));
    EXPECT_EQ(n.at(Role::kLeader), 1) << out;
    EXPECT_EQ(n.at(Role::kDefender), 1) << out;  // the second task of the list stays covered
    EXPECT_EQ(n.at(Role::kSupporter), 1) << out;
    EXPECT_EQ(n.at(Role::kNone), 1) << out;
  }
}

}  // namespace
}  // namespace naoloop::claims
