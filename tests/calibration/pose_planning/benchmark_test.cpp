// The accuracy benchmark: the Monte Carlo spread agrees with the Cramer-Rao bound, results are
// deterministic per seed, and backlash is absorbed with the fixed approach but not without it.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/pose_planning/accuracy_benchmark.h"
#include "planning_support.h"

namespace naoloop::pose_planning {
namespace {

using testing::default_setup;
using testing::kDeg;

BenchmarkOptions options(int trials, unsigned seed) {
  const PlannerSettings planner = load_planner_settings(default_planner_settings_file());
  BenchmarkOptions o;
  o.trials = trials;
  o.seed = seed;
  o.approach_offset = read_approach_offset(default_pose_file()).value_or(planner.approach_offset);
  o.working = planner.working;
  o.task_distances_m = {1.0, 3.0};
  return o;
}

BenchmarkResult run(const BenchmarkOptions& o) {
  return run_accuracy_benchmark(default_setup(), calibration::load_default_settings(),
                                read_pose_file(default_pose_file()), o);
}

// Wilson-Hilferty: the p quantile of chi^2_k / k for a standard normal quantile z.
double chi2_over_k(int k, double z) {
  const double a = 2.0 / (9.0 * k);
  return std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

TEST(Benchmark, MonteCarloSpreadAgreesWithTheBound) {
  // Encoder noise off: calibrate()'s weights are then the noise's, and it should reach the bound.
  // With K trials the squared RMS error of an efficient estimator is bound^2 chi^2_K / K. Two-sided
  // limits for a 1 % chance of a false alarm over the 21 parameters and 2 ground figures
  // (Bonferroni, alpha = 4.3e-4 each, z = 3.52): ratio RMS / bound in [0.83, 1.18] for K = 200,
  // widened by 5 % for the Huber loss and the model's nonlinearity. 200 trials of the 6 planned
  // poses take about 7 s on the 2-core machine (measured), so the test runs the full count.
  constexpr int kTrials = 200;
  constexpr double kZ = 3.52;
  const double upper = std::sqrt(chi2_over_k(kTrials, kZ)) * 1.05;
  const double lower = std::sqrt(chi2_over_k(kTrials, -kZ)) / 1.05;
  BenchmarkOptions o = options(kTrials, 11);
  o.joint_noise_rad = 0.0;
  const BenchmarkResult r = run(o);
  ASSERT_EQ(r.modes.size(), 1u);
  const ModeStatistics& m = r.modes.front();
  EXPECT_EQ(m.successes, kTrials);
  EXPECT_EQ(m.local_minima, 0);
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const double ratio = m.rms_error_rad[i] / r.bound_rad[i];
    EXPECT_GT(ratio, lower) << calibration::kParamNames[r.params[i]];
    EXPECT_LT(ratio, upper) << calibration::kParamNames[r.params[i]];
  }
  for (std::size_t d = 0; d < 2; ++d) {
    const double ratio = m.task_rms.ground_m[d] / r.task_bound.ground_m[d];
    EXPECT_GT(ratio, lower) << "ground " << d;
    EXPECT_LT(ratio, upper) << "ground " << d;
  }
  EXPECT_LE(m.efficiency, upper);
}

TEST(Benchmark, DeterministicPerSeed) {
  const BenchmarkResult a = run(options(3, 5));
  const BenchmarkResult b = run(options(3, 5));
  const BenchmarkResult c = run(options(3, 6));
  ASSERT_EQ(a.modes.size(), 1u);
  EXPECT_EQ(a.modes[0].rms_error_rad, b.modes[0].rms_error_rad);
  EXPECT_EQ(a.bound_rad, b.bound_rad);
  EXPECT_NE(a.modes[0].rms_error_rad, c.modes[0].rms_error_rad);
  const std::string json = benchmark_json(a, "poses.yaml");
  for (const char* key :
       {"\"success_rate\"", "\"rms_error_deg\"", "\"crlb_deg\"", "\"efficiency\"", "\"median_solve_ms\"",
        "\"median_iterations\"", "\"ground_error_mm\"", "\"ground_bound_mm\"", "\"1m\"", "\"3m\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
}

TEST(Benchmark, FixedApproachAbsorbsBacklashDirectApproachDoesNot) {
  const BenchmarkResult none = run(options(2, 21));
  BenchmarkOptions fixed = options(2, 21);
  fixed.backlash_rad = 0.5 * kDeg;
  const BenchmarkResult with_fixed = run(fixed);
  for (std::size_t i = 0; i < none.params.size(); ++i) {
    EXPECT_NEAR(with_fixed.modes[0].rms_error_all_rad[i], none.modes[0].rms_error_all_rad[i], 1e-6 * kDeg)
        << calibration::kParamNames[none.params[i]];
  }
  BenchmarkOptions direct = fixed;
  direct.approach = Approach::kDirect;
  direct.trials = 1;
  const BenchmarkResult with_direct = run(direct);
  EXPECT_EQ(with_direct.modes[0].successes, 0);
  double worst = 0;
  for (double e : with_direct.modes[0].rms_error_all_rad) worst = std::max(worst, e);
  EXPECT_GT(worst, 1.0 * kDeg);
}

TEST(Benchmark, AutomaticAndNumericDerivativesReachTheSameMinimumWithEncoderNoise) {
  BenchmarkOptions o = options(3, 31);
  o.modes = {calibration::DiffMode::kAutomatic, calibration::DiffMode::kNumericCentral};
  const BenchmarkResult r = run(o);
  ASSERT_EQ(r.modes.size(), 2u);
  for (const auto& m : r.modes) EXPECT_EQ(m.successes, 3);
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    EXPECT_NEAR(r.modes[0].rms_error_rad[i], r.modes[1].rms_error_rad[i], 1e-6 * kDeg);
  }
}

TEST(Benchmark, RejectsBadOptions) {
  BenchmarkOptions o = options(1, 1);
  o.noise_px = 0.0;
  EXPECT_THROW(run(o), std::invalid_argument);
  o = options(0, 1);
  EXPECT_THROW(run(o), std::invalid_argument);
  EXPECT_THROW(approach_from_name("sideways"), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::pose_planning
