#include "team/core/min_max_assignment.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <stdexcept>

namespace naoloop::team {
namespace {

// An element of the ordered group Z^k, compared from the last (largest cost rank) component down,
// or +infinity.
struct Lex {
  bool infinite = false;
  std::vector<long long> count;
};

Lex zero(std::size_t k) { return {false, std::vector<long long>(k, 0)}; }
Lex infinity() { return {true, {}}; }

bool less(const Lex& a, const Lex& b) {
  if (a.infinite) return false;
  if (b.infinite) return true;
  for (std::size_t i = a.count.size(); i-- > 0;) {
    if (a.count[i] != b.count[i]) return a.count[i] < b.count[i];
  }
  return false;
}

void add(Lex* a, const Lex& b, long long sign) {  // a += sign * b (b finite; a stays infinite if it is)
  if (a->infinite) return;
  for (std::size_t i = 0; i < a->count.size(); ++i) a->count[i] += sign * b.count[i];
}

// Hungarian algorithm (shortest augmenting paths with potentials) on an n x m matrix of ranks,
// n <= m: returns row -> column.
std::vector<int> hungarian(const std::vector<std::vector<int>>& rank, std::size_t m, std::size_t k) {
  const std::size_t n = rank.size();
  std::vector<Lex> u(n + 1, zero(k)), v(m + 1, zero(k));
  std::vector<std::size_t> p(m + 1, 0), way(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<Lex> minv(m + 1, infinity());
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const std::size_t i0 = p[j0];
      Lex delta = infinity();
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        Lex cur = zero(k);
        cur.count[static_cast<std::size_t>(rank[i0 - 1][j - 1])] += 1;
        add(&cur, u[i0], -1);
        add(&cur, v[j], -1);
        if (less(cur, minv[j])) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (less(minv[j], delta)) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          add(&u[p[j]], delta, +1);
          add(&v[j], delta, -1);
        } else {
          add(&minv[j], delta, -1);
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (std::size_t j = 1; j <= m; ++j) {
    if (p[j] != 0) row_to_col[p[j] - 1] = static_cast<int>(j - 1);
  }
  return row_to_col;
}

void check(const std::vector<std::vector<double>>& cost) {
  for (const auto& row : cost) {
    if (row.size() != cost.front().size())
      throw std::invalid_argument("min_max_assignment: ragged cost matrix");
    for (double c : row) {
      if (!std::isfinite(c)) throw std::invalid_argument("min_max_assignment: non-finite cost");
    }
  }
}

}  // namespace

std::vector<int> min_max_assignment(const std::vector<std::vector<double>>& cost) {
  if (cost.empty()) return {};
  check(cost);
  const std::size_t robots = cost.size();
  const std::size_t tasks = cost.front().size();
  if (tasks == 0) return std::vector<int>(robots, -1);

  std::vector<double> values;
  for (const auto& row : cost) values.insert(values.end(), row.begin(), row.end());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  auto rank_of = [&](double c) {
    return static_cast<int>(std::lower_bound(values.begin(), values.end(), c) - values.begin());
  };

  const bool transpose = robots > tasks;  // the algorithm wants rows <= columns
  const std::size_t rows = transpose ? tasks : robots;
  const std::size_t cols = transpose ? robots : tasks;
  std::vector<std::vector<int>> rank(rows, std::vector<int>(cols, 0));
  for (std::size_t r = 0; r < robots; ++r) {
    for (std::size_t t = 0; t < tasks; ++t) {
      (transpose ? rank[t][r] : rank[r][t]) = rank_of(cost[r][t]);
    }
  }
  const std::vector<int> row_to_col = hungarian(rank, cols, values.size());
  if (!transpose) return row_to_col;
  std::vector<int> robot_to_task(robots, -1);
  for (std::size_t t = 0; t < tasks; ++t)
    robot_to_task[static_cast<std::size_t>(row_to_col[t])] = static_cast<int>(t);
  return robot_to_task;
}

std::vector<double> sorted_costs_descending(const std::vector<std::vector<double>>& cost,
                                            const std::vector<int>& robot_to_task) {
  std::vector<double> costs;
  for (std::size_t r = 0; r < robot_to_task.size() && r < cost.size(); ++r) {
    if (robot_to_task[r] >= 0) costs.push_back(cost[r][static_cast<std::size_t>(robot_to_task[r])]);
  }
  std::sort(costs.begin(), costs.end(), std::greater<double>());
  return costs;
}

bool lexicographically_less(const std::vector<double>& a, const std::vector<double>& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace naoloop::team
