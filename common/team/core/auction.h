// The second assignment method: a sequential auction in a fixed global order.
//
// Every robot computes every robot's bid (its travel-time cost for each task) from the states it has
// heard, then awards the tasks one by one in the situation's priority order, each to the lowest bid
// among the robots still free (ties to the lower robot index, i.e. the lower player number). The bids
// are implicit in the heard states, so no bid messages are sent.
//
// Consistency: the result is a deterministic function of the bid matrix, so robots that heard the
// same states (and hold the same previous assignment for the hysteresis bonus) award the same tasks.
// Robots with different information may disagree; because each award depends only on the tasks
// before it, a difference in a late task's bids cannot change an earlier task's winner.
// Unlike the min-max matching it is greedy: the first tasks get the best robots, the last ones the
// leftovers (its longest walk can be longer).
#pragma once

#include <vector>

namespace naoloop::team {

// bids[robot][task]; tasks awarded in column order. Returns robot -> task (-1: no task left).
// Throws std::invalid_argument for ragged or non-finite input.
std::vector<int> sequential_auction(const std::vector<std::vector<double>>& bids);

}  // namespace naoloop::team
