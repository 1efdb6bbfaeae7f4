#include "robot/sensing/loop_stats.h"

#include <gtest/gtest.h>

#include "robot/sensing/truth_summary.h"

namespace naoloop::sensing {
namespace {

TEST(LoopStats, PercentilesAreNearestRank) {
  LoopStats stats;
  for (int i = 1; i <= 100; ++i) stats.add_latency_ms(static_cast<double>(i));
  const auto doc = stats.to_json();
  EXPECT_EQ(doc["latency_ms"]["p50"].get<double>(), 50.0);
  EXPECT_EQ(doc["latency_ms"]["p99"].get<double>(), 99.0);
  EXPECT_EQ(doc["latency_ms"]["max"].get<double>(), 100.0);
  EXPECT_EQ(doc["commands"].get<std::size_t>(), 100u);
  EXPECT_EQ(doc["jitter_ms"]["count"].get<std::size_t>(), 0u);
}

TEST(TruthSummary, ReportsTheDistanceForwardAndTheFirstFall) {
  TruthSummary truth(5.3, 7, 0.012, 0.0, 4);
  for (int k = 0; k <= 100; ++k) {
    TruthSample s;
    s.cycle = static_cast<std::uint64_t>(k);
    s.time_s = k * 0.012;
    s.torso_in_world.translation() = Eigen::Vector3d(0.01 * k, 0.001 * k, 0.3);
    s.fallen = k >= 90;
    truth.add(s);
  }
  const auto doc = truth.to_json();
  EXPECT_TRUE(doc["fell"].get<bool>());
  EXPECT_NEAR(doc["fall_time_s"].get<double>(), 90 * 0.012, 1e-12);
  EXPECT_NEAR(doc["distance_m"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(doc["lateral_m"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(doc["samples"].size(), 26u);  // cycles 0, 4, ..., 100
  EXPECT_EQ(doc["cycles"].get<int>(), 101);
}

TEST(TruthSummary, DistanceOnAnInclinedFloorIsAlongTheSlope) {
  TruthSummary truth(5.3, 1, 0.012, 10.0, 1);
  TruthSample s;
  truth.add(s);
  s.torso_in_world.translation() = Eigen::Vector3d(std::cos(10.0 * M_PI / 180.0), 0.0, 0.0);
  truth.add(s);
  EXPECT_NEAR(truth.to_json()["distance_m"].get<double>(), 1.0, 1e-12);
}

}  // namespace
}  // namespace naoloop::sensing
