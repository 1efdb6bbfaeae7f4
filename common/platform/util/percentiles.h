// Nearest-rank percentiles of a set of measurements (latencies, jitter), as benchmarks report them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace naoloop::util {

struct Percentiles {
  double p50 = 0, p99 = 0, max = 0, mean = 0;
  std::size_t count = 0;
};

// All zero when `values` is empty.
inline Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  p.count = values.size();
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  auto rank = [&](double q) {
    const std::size_t n = values.size();
    const auto index = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
    return values[std::min(n - 1, index == 0 ? 0 : index - 1)];
  };
  p.p50 = rank(0.50);
  p.p99 = rank(0.99);
  p.max = values.back();
  p.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  return p;
}

}  // namespace naoloop::util
