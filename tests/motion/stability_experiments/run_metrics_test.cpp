// The experiment metrics from a trace: peak, RMS and settling time against hand-computed values.
#include "motion/stability_experiments/run_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::stability_experiments {
namespace {

TEST(RunMetrics, SettleTimeIsTheEndOfTheLastCycleOutsideTheBand) {
  const std::vector<double> e = {0.01, 0.1, -0.08, 0.02, 0.01};
  const RunMetrics m = metrics_of(e, 0.01, 0.05, false, 0.05);
  EXPECT_DOUBLE_EQ(m.peak_torso_rad, 0.1);
  EXPECT_NEAR(m.settle_s, 0.03, 1e-12);  // cycle 2 is the last outside +-0.05
  EXPECT_NEAR(m.rms_torso_rad, std::sqrt((1e-4 + 1e-2 + 6.4e-3 + 4e-4 + 1e-4) / 5.0), 1e-12);
  EXPECT_FALSE(m.fell);
}

TEST(RunMetrics, AnErrorInsideTheBandSettlesAtOnceAndAFallScoresTheWholeWindow) {
  EXPECT_EQ(metrics_of({0.01, -0.02}, 0.01, 0.05, false, 2.0).settle_s, 0.0);
  const RunMetrics fell = metrics_of({0.01, 0.3}, 0.01, 0.05, true, 2.5);
  EXPECT_TRUE(fell.fell);
  EXPECT_EQ(fell.settle_s, 2.5);
}

}  // namespace
}  // namespace naoloop::stability_experiments
