// The stability experiments on the physics-simulated NAO: deterministic for a seed, and the impulse that
// separates no feedback from every balance controller (physics runs: labelled integration).
#include "motion/stability_experiments/experiments.h"

#include <gtest/gtest.h>

namespace naoloop::stability_experiments {
namespace {

TEST(StabilityExperiments, TheSameSeedGivesTheSameMetrics) {
  const ExperimentPlan plan = ExperimentPlan::quick();
  const Scenario s = walk_in_place_impulse(plan, ImpulseDirection::kBack, 1.5);
  RunSettings settings;
  settings.seed = 7;
  Trace a_trace, b_trace;
  const RunMetrics a = run_scenario(s, named_controller("ours"), settings, &a_trace);
  const RunMetrics b = run_scenario(s, named_controller("ours"), settings, &b_trace);
  EXPECT_EQ(a.fell, b.fell);
  EXPECT_EQ(a.peak_torso_rad, b.peak_torso_rad);
  EXPECT_EQ(a.settle_s, b.settle_s);
  EXPECT_EQ(a.rms_torso_rad, b.rms_torso_rad);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a_trace.angle_rad, b_trace.angle_rad);
  ASSERT_GT(a_trace.angle_rad.size(), 300u);  // the whole run, 10 ms frames
}

// The magnitude comes from the measurements in common/motion/stability_experiments/README.md (full plan, seed
// 1: none falls at 2.75 N s from the back, unsw / mrl / ours peak at 0.39 / 0.31 / 0.21 rad and stay up).
// Since the inertial board reports its gyro averaged over the cycle (physics/README.md) unsw falls at
// 2.75 N s from the back; at 2.5 none still falls and the three stay up.
constexpr double kSeparatingImpulseNs = 2.5;
constexpr ImpulseDirection kSeparatingDirection = ImpulseDirection::kBack;

TEST(StabilityExperiments, WithoutFeedbackTheRobotFallsFromAnImpulseEveryControllerSurvives) {
  const ExperimentPlan plan = ExperimentPlan::full();
  const Scenario s = walk_in_place_impulse(plan, kSeparatingDirection, kSeparatingImpulseNs);
  const RunSettings settings;
  EXPECT_TRUE(run_scenario(s, named_controller("none"), settings).fell);
  for (const char* name : {"unsw", "mrl", "ours"}) {
    EXPECT_FALSE(run_scenario(s, named_controller(name), settings).fell) << name;
  }
}

}  // namespace
}  // namespace naoloop::stability_experiments
