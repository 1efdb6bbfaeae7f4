// MacAlpine's lexicographic min-max matching against a naive brute force over every matching.
#include "team/core/min_max_assignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

namespace naoloop::team {
namespace {

// Every way to pair min(robots, tasks) robots and tasks, each at most once; the lexicographically
// smallest sorted-descending cost vector.
void search(const std::vector<std::vector<double>>& cost, std::size_t robot, std::vector<int>* current,
            std::vector<bool>* used, std::size_t pairs_left, std::vector<double>* best, bool* found) {
  const std::size_t robots = cost.size();
  if (robot == robots) {
    if (pairs_left != 0) return;
    const std::vector<double> v = sorted_costs_descending(cost, *current);
    if (!*found || lexicographically_less(v, *best)) {
      *best = v;
      *found = true;
    }
    return;
  }
  if (robots - robot > pairs_left) {  // this robot may stay without a task
    (*current)[robot] = -1;
    search(cost, robot + 1, current, used, pairs_left, best, found);
  }
  if (pairs_left == 0) return;
  for (std::size_t t = 0; t < cost[robot].size(); ++t) {
    if ((*used)[t]) continue;
    (*used)[t] = true;
    (*current)[robot] = static_cast<int>(t);
    search(cost, robot + 1, current, used, pairs_left - 1, best, found);
    (*used)[t] = false;
  }
  (*current)[robot] = -1;
}

std::vector<double> brute_force_optimum(const std::vector<std::vector<double>>& cost) {
  std::vector<int> current(cost.size(), -1);
  std::vector<bool> used(cost.front().size(), false);
  std::vector<double> best;
  bool found = false;
  search(cost, 0, &current, &used, std::min(cost.size(), cost.front().size()), &best, &found);
  return best;
}

void expect_valid(const std::vector<std::vector<double>>& cost, const std::vector<int>& a) {
  ASSERT_EQ(a.size(), cost.size());
  std::set<int> tasks;
  std::size_t pairs = 0;
  for (int t : a) {
    if (t < 0) continue;
    ASSERT_LT(t, static_cast<int>(cost.front().size()));
    EXPECT_TRUE(tasks.insert(t).second) << "task " << t << " given twice";
    ++pairs;
  }
  EXPECT_EQ(pairs, std::min(cost.size(), cost.front().size()));
}

TEST(MinMaxAssignment, MinimisesTheLongestWalkNotTheSum) {
  // The least sum (0 + 6) walks 6 at most; min-max walks 5 and 5.
  const std::vector<std::vector<double>> cost = {{0, 5}, {5, 6}};
  EXPECT_EQ(min_max_assignment(cost), (std::vector<int>{1, 0}));
}

TEST(MinMaxAssignment, ThenMinimisesTheSecondLongest) {
  // Every matching has a 9 (robot 2); among them the second largest decides: 2 beats 7.
  const std::vector<std::vector<double>> cost = {{1, 7, 2}, {7, 1, 2}, {9, 9, 9}};
  const std::vector<int> a = min_max_assignment(cost);
  EXPECT_EQ(sorted_costs_descending(cost, a), (std::vector<double>{9, 1, 1}));
}

TEST(MinMaxAssignment, EqualsTheBruteForceOptimumOnRandomSmallTeams) {
  std::mt19937_64 rng(14);
  std::uniform_int_distribution<int> robot_count(1, 5);
  std::uniform_int_distribution<int> task_count(1, 6);
  std::uniform_real_distribution<double> real(0.0, 30.0);
  std::uniform_int_distribution<int> small(1, 4);  // many ties
  for (int trial = 0; trial < 600; ++trial) {
    const std::size_t robots = static_cast<std::size_t>(robot_count(rng));
    const std::size_t tasks = static_cast<std::size_t>(task_count(rng));
    const bool ties = trial % 2 == 1;
    std::vector<std::vector<double>> cost(robots, std::vector<double>(tasks));
    for (auto& row : cost) {
      for (double& c : row) c = ties ? small(rng) : real(rng);
    }
    const std::vector<int> a = min_max_assignment(cost);
    expect_valid(cost, a);
    EXPECT_EQ(sorted_costs_descending(cost, a), brute_force_optimum(cost))
        << "trial " << trial << ": " << robots << " robots, " << tasks << " tasks";
  }
}

TEST(MinMaxAssignment, EqualMatricesGiveEqualAnswers) {
  const std::vector<std::vector<double>> cost = {{2, 2, 2}, {2, 2, 2}, {2, 2, 2}};
  EXPECT_EQ(min_max_assignment(cost), min_max_assignment(cost));
}

TEST(MinMaxAssignment, EmptyAndBadInput) {
  EXPECT_TRUE(min_max_assignment({}).empty());
  EXPECT_EQ(min_max_assignment({{}, {}}), (std::vector<int>{-1, -1}));
  EXPECT_THROW(min_max_assignment({{1, 2}, {3}}), std::invalid_argument);
  EXPECT_THROW(min_max_assignment({{1, INFINITY}}), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::team
