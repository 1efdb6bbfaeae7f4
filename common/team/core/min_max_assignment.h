// MacAlpine's assignment ("Positioning to Win"): of all the ways to give each robot its own task,
// the one whose costs, sorted from the largest down, are lexicographically smallest: minimise the
// longest walk, then the second longest, and so on.
//
// Exact and polynomial: the sorted-descending comparison of two matchings of the same size equals
// comparing, from the largest distinct cost value down, how many edges of each value they use (fewer
// is better). Those count vectors form an ordered group (integer vectors, lexicographic order), so
// the Hungarian algorithm run on them (edge (r, t) costs the unit vector of its cost's rank) finds the
// lexicographic optimum exactly, with no floating-point weights: O(n^2 m k) for n robots, m tasks and
// k distinct cost values. Ties (several optimal matchings) are broken deterministically by the
// algorithm's order, so equal matrices give equal answers.
#pragma once

#include <vector>

namespace naoloop::team {

// cost[robot][task], every row the same length, finite values. Returns robot -> task: min(robots,
// tasks) pairs, each robot and each task at most once; -1 for a robot left without a task (more
// robots than tasks). Empty input: empty result. Throws std::invalid_argument for ragged or non-finite input.
std::vector<int> min_max_assignment(const std::vector<std::vector<double>>& cost);

// The costs of an assignment sorted from the largest down (robots without a task skipped).
std::vector<double> sorted_costs_descending(const std::vector<std::vector<double>>& cost,
                                            const std::vector<int>& robot_to_task);

// True when a is lexicographically smaller than b (both sorted descending, equal length).
bool lexicographically_less(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace naoloop::team
