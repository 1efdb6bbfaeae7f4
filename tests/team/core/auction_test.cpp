// The sequential auction: tasks in order, each to the lowest free bidder, ties to the lower robot.
#include "team/core/auction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace naoloop::team {
namespace {

TEST(Auction, AwardsTasksInOrderToTheLowestFreeBidder) {
  // Task 0 goes to robot 1 (cheapest); task 1's cheapest is robot 1 too, so robot 0 gets it.
  const std::vector<std::vector<double>> bids = {{5, 3, 9}, {1, 1, 9}, {7, 8, 2}};
  EXPECT_EQ(sequential_auction(bids), (std::vector<int>{1, 0, 2}));
}

TEST(Auction, TiesGoToTheLowerRobot) {
  EXPECT_EQ(sequential_auction({{2, 2}, {2, 2}}), (std::vector<int>{0, 1}));
}

TEST(Auction, RobotsBeyondTheTasksGetNone) {
  EXPECT_EQ(sequential_auction({{3}, {1}, {2}}), (std::vector<int>{-1, 0, -1}));
}

TEST(Auction, IsGreedyWhereMinMaxIsNot) {
  // The first task takes robot 0; robot 1 must walk 10 for the second. Min-max would pay 4 at most.
  const std::vector<std::vector<double>> bids = {{1, 4}, {2, 10}};
  EXPECT_EQ(sequential_auction(bids), (std::vector<int>{0, 1}));
}

TEST(Auction, RejectsRaggedOrNonFiniteBids) {
  EXPECT_THROW(sequential_auction({{1, 2}, {1}}), std::invalid_argument);
  EXPECT_THROW(sequential_auction({{1, NAN}}), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::team
