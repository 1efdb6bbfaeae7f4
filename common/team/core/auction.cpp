#include "team/core/auction.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace naoloop::team {

std::vector<int> sequential_auction(const std::vector<std::vector<double>>& bids) {
  if (bids.empty()) return {};
  const std::size_t tasks = bids.front().size();
  for (const auto& row : bids) {
    if (row.size() != tasks) throw std::invalid_argument("sequential_auction: ragged bid matrix");
    for (double b : row) {
      if (!std::isfinite(b)) throw std::invalid_argument("sequential_auction: non-finite bid");
    }
  }
  std::vector<int> robot_to_task(bids.size(), -1);
  for (std::size_t t = 0; t < tasks; ++t) {
    int winner = -1;
    for (std::size_t r = 0; r < bids.size(); ++r) {
      if (robot_to_task[r] >= 0) continue;
      if (winner < 0 || bids[r][t] < bids[static_cast<std::size_t>(winner)][t]) winner = static_cast<int>(r);
    }
    if (winner < 0) break;  // every robot has a task
    robot_to_task[static_cast<std::size_t>(winner)] = static_cast<int>(t);
  }
  return robot_to_task;
}

}  // namespace naoloop::team
