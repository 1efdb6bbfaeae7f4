// The filter on the benchmark's simulated worlds (the filter reads odometry and percepts only; these
// tests judge it against the truth): it converges from the known start, tracks a walk, recovers from
// a kidnap, and stays on our half for a mirrored start from the re-entry poses.
#include "localization/amcl/amcl.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "localization/localization_bench/localization_metrics.h"
#include "localization/localization_bench/localization_run.h"

namespace naoloop::amcl {
namespace {

using localization_bench::Calibration;
using FilterRun = localization_bench::RunFrames;

const kinematics::NaoModel& nao() {
  static const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  return model;
}

struct Fixture {
  field::FieldModel field{field::FieldDimensions{}};
  localization_bench::WorldSettings settings;
  std::vector<localization_bench::Scenario> scenarios;

  explicit Fixture(std::uint64_t seed) {
    scenarios = localization_bench::benchmark_scenarios(field.dimensions(),
                                                        localization_bench::quick_durations(), seed);
  }
  FilterRun run(const std::string& scenario_name, std::uint64_t seed, const std::string& method = "amcl",
                Calibration c = Calibration::kCalibrated) {
    for (const auto& s : scenarios) {
      if (s.name != scenario_name) continue;
      const auto world = localization_bench::simulate_world(s, c, field, nao(),
                                                            camera::load_default_cameras(), settings, seed);
      for (const auto& m : localization_bench::benchmark_methods()) {
        if (m.name == method) return localization_bench::run_filter(world, s, m, field, settings, seed);
      }
    }
    ADD_FAILURE() << "no " << scenario_name << " / " << method;
    return {};
  }
};

double error_m(const localization_bench::FrameRecord& r) {
  return (r.estimate.position_m() - r.truth.position_m()).norm();
}

TEST(Amcl, ConvergesFromTheKnownStartAndTracksAWalk) {
  Fixture f(1);
  const FilterRun run = f.run("walk", 1);
  ASSERT_GT(run.size(), 200u);
  for (const auto& r : run) {
    if (r.t_s > 1.0) {
      EXPECT_LT(error_m(r), 0.15) << "t = " << r.t_s;
    }
  }
  const auto t = localization_bench::tracking_figures({&run}, 2.0);
  EXPECT_LT(t.position_rmse_m, 0.05);
  EXPECT_LT(t.heading_rmse_deg, 2.0);
  EXPECT_GT(t.nees, 0.5);
  EXPECT_LT(t.nees, 10.0);
}

TEST(Amcl, RecoversFromAKidnap) {
  Fixture f(1);
  const FilterRun run = f.run("kidnap", 1);
  const auto k = localization_bench::kidnap_figures({&run}, {&run});
  EXPECT_EQ(k.kidnaps, 1);
  EXPECT_EQ(k.recovered, 1);
  EXPECT_LT(k.recovery_median_s, 5.0);
}

TEST(Amcl, AKidnapRunKeepsTheCloudAtTheKidnapAndOneAndThreeSecondsAfter) {
  Fixture f(1);
  const FilterRun run = f.run("kidnap", 1);
  std::vector<double> kept_s;
  double kidnap_s = -1.0;
  for (const auto& r : run) {
    if (r.kidnapped) kidnap_s = r.t_s;
    if (r.cloud_m.empty()) continue;
    kept_s.push_back(r.t_s - kidnap_s);
    EXPECT_EQ(static_cast<int>(r.cloud_m.size()), r.particles);
  }
  ASSERT_EQ(kept_s.size(), 3u);  // one kidnap in the quick run
  EXPECT_NEAR(kept_s[0], 0.0, 1e-9);
  EXPECT_NEAR(kept_s[1], 1.0, 1e-9);
  EXPECT_NEAR(kept_s[2], 3.0, 1e-9);
}

TEST(Amcl, StaysOnOurHalfForAMirroredStartFromTheReentryPoses) {
  for (const std::uint64_t seed : {1u, 2u}) {
    Fixture f(seed);
    const FilterRun run = f.run("mirrored_start", seed);
    EXPECT_DOUBLE_EQ(localization_bench::side_correct_share({&run}, 0.0), 1.0) << "seed " << seed;
    for (const auto& r : run) {
      if (r.truth.x_m < -0.5) {
        EXPECT_LT(r.estimate.x_m, 0.0) << "t = " << r.t_s;
      }
      if (r.t_s > 3.0) {
        EXPECT_LT(error_m(r), 0.2) << "t = " << r.t_s;
      }
    }
  }
}

// A filter put on the wrong half (the mirror image of the truth, where every field feature fits as
// well) is taken to the right one by the teammates' ball once the robot sees the ball; with the ball
// ignored it stays there.
FilterRun run_from_the_mirror_image(bool ball_decides_side) {
  Fixture f(1);
  localization_bench::ScenarioDurations durations;
  durations.walk_s = 60.0;
  const localization_bench::Scenario walk =
      localization_bench::benchmark_scenarios(f.field.dimensions(), durations, 1).front();
  EXPECT_EQ(walk.name, "walk");
  const auto world = localization_bench::simulate_world(walk, Calibration::kCalibrated, f.field, nao(),
                                                        camera::load_default_cameras(), f.settings, 1);
  const percepts::FixedCovarianceModel model(f.settings.fixed);
  AmclParameters p;
  p.ball_decides_side = ball_decides_side;
  Amcl filter(f.field, p, 7);
  filter.reset_to({walk.script.start.mirrored()}, {0.1, 0.1, 0.05});
  FilterRun run;
  for (std::size_t i = 0; i < world.truth.size(); ++i) {
    std::vector<percepts::Percept> percepts;
    for (const auto& v : world.views[i]) {
      for (const auto& px : v.features) {
        if (auto q = percepts::percept_from_pixel(px, v.believed, v.id, model, 0.1)) percepts.push_back(*q);
      }
    }
    if (i > 0) filter.predict(world.odometry[i]);
    filter.update(percepts,
                  localization_bench::ball_sighting(world.views[i], world.team_ball[i], model, f.settings));
    localization_bench::FrameRecord r;
    r.t_s = world.truth[i].t_s;
    r.truth = world.truth[i].pose;
    r.estimate = filter.estimate().pose;
    run.push_back(r);
  }
  return run;
}

TEST(Amcl, TheTeammatesBallTakesAFilterOnTheWrongHalfToTheRightOne) {
  const FilterRun with_ball = run_from_the_mirror_image(true);
  const FilterRun without = run_from_the_mirror_image(false);
  ASSERT_GT(with_ball.size(), 200u);
  // The first frames are on the wrong half in both.
  EXPECT_EQ(localization_bench::side_correct_share({&with_ball}, 0.0) < 1.0, true);
  EXPECT_LT(localization_bench::side_correct_share({&without}, 0.0), 0.05);
  // With the ball, the right half once the robot has seen it, in three sightings, where the team
  // says and not rolling (seed 1: from 52 s on), and close to the truth.
  EXPECT_DOUBLE_EQ(localization_bench::side_correct_share({&with_ball}, 55.0), 1.0);
  EXPECT_LT(error_m(with_ball.back()), 0.15);
}

TEST(Amcl, KldSamplingShrinksAConvergedCloudWithinItsBounds) {
  Fixture f(1);
  const FilterRun run = f.run("walk", 1);
  const AmclParameters p;
  for (const auto& r : run) {
    EXPECT_GE(r.particles, p.min_particles);
    EXPECT_LE(r.particles, p.max_particles);
  }
  EXPECT_LT(run.back().particles, p.max_particles / 4);
  const FilterRun plain = f.run("walk", 1, "plain_mcl");
  for (const auto& r : plain) EXPECT_EQ(r.particles, 500);
}

TEST(Amcl, TheSameSeedGivesTheSameEstimates) {
  Fixture f(3);
  const FilterRun a = f.run("walk", 3), b = f.run("walk", 3);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); i += 25) {
    EXPECT_EQ(a[i].estimate.x_m, b[i].estimate.x_m);
    EXPECT_EQ(a[i].estimate.theta_rad, b[i].estimate.theta_rad);
  }
}

TEST(Amcl, ThePenaltyReentryPosesAreOnBothSideLinesOfOurHalf) {
  const auto poses = penalty_reentry_poses(field::FieldDimensions{});
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses[0].x_m, -3.2);
  EXPECT_DOUBLE_EQ(poses[1].x_m, -3.2);
  EXPECT_DOUBLE_EQ(poses[0].y_m, 3.0);
  EXPECT_DOUBLE_EQ(poses[1].y_m, -3.0);
  EXPECT_DOUBLE_EQ(poses[0].theta_rad, -field::kPi / 2);  // facing into the field
  EXPECT_DOUBLE_EQ(poses[1].theta_rad, field::kPi / 2);

  field::FieldModel field{field::FieldDimensions{}};
  Amcl filter(field, {}, 1);
  filter.reset_to_penalty_reentry();
  int left = 0, right = 0;
  for (const Particle& p : filter.particles()) {
    EXPECT_LT(p.pose.x_m, -2.8);
    (p.pose.y_m > 0 ? left : right)++;
  }
  EXPECT_EQ(left, right);
}

TEST(Amcl, BadInputIsRefused) {
  field::FieldModel field{field::FieldDimensions{}};
  AmclParameters p;
  p.min_particles = 3000;
  EXPECT_THROW(Amcl(field, p, 1), std::invalid_argument);
  p = {};
  p.alpha_fast = p.alpha_slow / 2;
  EXPECT_THROW(Amcl(field, p, 1), std::invalid_argument);
  Amcl filter(field, {}, 1);
  EXPECT_THROW(filter.predict({std::nan(""), 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(filter.reset_to({}, {}), std::invalid_argument);
  BallSighting nan_ball;
  nan_ball.team_field_m.x() = std::nan("");
  EXPECT_THROW(filter.update({}, nan_ball), std::invalid_argument);
  p = {};
  p.mirror_share = 1.5;
  EXPECT_THROW(Amcl(field, p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::amcl
