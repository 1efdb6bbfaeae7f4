// MRPT's Monte Carlo localization behind its adapter: the map MRPT holds is the field's paint, the
// observation holds every percept's position, bad parameters are refused, and on the benchmark's
// scripted walk (the filter reads odometry and percepts only; the test judges it against the truth)
// it tracks from the known start, the same for the same seed.
#include "localization/mrpt_mcl/mrpt_mcl.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "localization/localization_bench/localization_metrics.h"
#include "localization/localization_bench/localization_run.h"

namespace naoloop::mrpt_mcl {
namespace {

const field::FieldModel& spl_field() {
  static const field::FieldModel model{field::FieldDimensions{}};
  return model;
}

double distance_to_paint_m(const Eigen::Vector2d& p) {
  double d = (spl_field().nearest_line_point(p) - p).norm();
  for (const field::FieldPoint& mark : spl_field().points_of(field::FeatureType::kPenaltyMark)) {
    d = std::min(d, (mark.position_m - p).norm());
  }
  return std::min(d, p.norm());  // the centre mark
}

TEST(MrptMcl, TheMapMrptHoldsIsTheFieldsPaintEveryFewCentimetres) {
  const MrptMcl filter(spl_field(), {}, 1);
  const std::vector<Eigen::Vector2d> points = filter.map_points();
  const std::vector<Eigen::Vector2d> paint = field_paint_points(spl_field(), 0.02);
  ASSERT_EQ(points.size(), paint.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(points[i].x(), paint[i].x(), 1e-6);
    EXPECT_NEAR(points[i].y(), paint[i].y(), 1e-6);
    EXPECT_LT(distance_to_paint_m(points[i]), 1e-6);
  }
  // Dense: every point of every line and of the circle within 1 cm of a map point.
  std::vector<Eigen::Vector2d> probes;
  for (const field::LineSegment& s : spl_field().segments()) {
    for (double t = 0.0; t <= 1.0; t += 0.0137) probes.push_back(s.start_m + t * (s.end_m - s.start_m));
  }
  for (double a = 0.0; a < 6.28; a += 0.0113) {
    probes.push_back(spl_field().centre_circle_radius_m() * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  for (const Eigen::Vector2d& q : probes) {
    double nearest = 1e9;
    for (const Eigen::Vector2d& p : points) nearest = std::min(nearest, (p - q).norm());
    EXPECT_LE(nearest, 0.0101) << q.transpose();
  }
}

TEST(MrptMcl, TheObservationHoldsEveryPerceptsPositionInTheRobotFrame) {
  MrptMcl filter(spl_field(), {}, 1);
  std::vector<percepts::Percept> seen(3);
  seen[0].type = field::FeatureType::kLine;
  seen[0].position_m = {1.25, -0.5};
  seen[1].type = field::FeatureType::kLCorner;
  seen[1].position_m = {2.0, 0.75};
  seen[1].orientation_rad = 0.3;
  seen[2].type = field::FeatureType::kGoalPost;
  seen[2].position_m = {3.5, -1.0};
  filter.update(seen);
  const std::vector<Eigen::Vector2d> points = filter.last_observation_points();
  ASSERT_EQ(points.size(), seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_NEAR(points[i].x(), seen[i].position_m.x(), 1e-6);
    EXPECT_NEAR(points[i].y(), seen[i].position_m.y(), 1e-6);
  }
  seen[0].position_m.x() = std::nan("");
  EXPECT_THROW(filter.update(seen), std::invalid_argument);
}

TEST(MrptMcl, RefusesParametersOutOfRange) {
  MrptMclParameters p;
  p.sigma_dist_m2 = 0.0;
  EXPECT_THROW(MrptMcl(spl_field(), p, 1), std::invalid_argument);
  p = {};
  p.max_particles = p.min_particles - 1;
  EXPECT_THROW(MrptMcl(spl_field(), p, 1), std::invalid_argument);
  p = {};
  p.motion.theta_per_rad = -0.1;
  EXPECT_THROW(MrptMcl(spl_field(), p, 1), std::invalid_argument);
}

TEST(MrptMcl, TheResetsSpreadTheCloudAroundTheirPoses) {
  MrptMcl filter(spl_field(), {}, 1);
  filter.reset_to({{1.0, -2.0, 0.5}}, {0.1, 0.1, 0.05});
  const amcl::PoseEstimate e = filter.estimate();
  EXPECT_NEAR(e.pose.x_m, 1.0, 0.02);
  EXPECT_NEAR(e.pose.y_m, -2.0, 0.02);
  EXPECT_NEAR(e.pose.theta_rad, 0.5, 0.01);
  EXPECT_NEAR(e.covariance(0, 0), 0.01 / 3, 0.001);  // uniform over +-0.1 m
  EXPECT_EQ(filter.particle_count(), MrptMclParameters{}.max_particles);
  filter.reset_to_penalty_reentry();
  EXPECT_NEAR(filter.estimate().pose.y_m, 0.0, 0.1);  // both side lines, one mean between them
  EXPECT_GT(filter.estimate().covariance(1, 1), 8.0);
}

struct Walk {
  std::vector<localization_bench::Scenario> scenarios;
  localization_bench::WorldSettings settings;

  explicit Walk(std::uint64_t seed)
      : scenarios(localization_bench::benchmark_scenarios(spl_field().dimensions(),
                                                          localization_bench::quick_durations(), seed)) {}
  localization_bench::RunFrames run(std::uint64_t seed) const {
    static const kinematics::NaoModel nao = kinematics::NaoModel::load_default();
    const localization_bench::World world =
        localization_bench::simulate_world(scenarios.front(), localization_bench::Calibration::kCalibrated,
                                           spl_field(), nao, camera::load_default_cameras(), settings, seed);
    for (const localization_bench::MethodSpec& m : localization_bench::benchmark_methods()) {
      if (m.name == "baseline") {
        return localization_bench::run_filter(world, scenarios.front(), m, spl_field(), settings, seed);
      }
    }
    ADD_FAILURE() << "no baseline method";
    return {};
  }
};

TEST(MrptMcl, TracksTheScriptedWalkFromTheKnownStart) {
  const Walk walk(1);
  ASSERT_EQ(walk.scenarios.front().name, "walk");
  const localization_bench::RunFrames run = walk.run(1);
  ASSERT_GT(run.size(), 200u);
  for (const localization_bench::FrameRecord& r : run) {
    // Seed 1 here: at worst 0.061 m and 0.031 rad, RMSE 0.021 m and 0.43 deg (after 2 s).
    EXPECT_LT((r.estimate.position_m() - r.truth.position_m()).norm(), 0.12) << "t = " << r.t_s;
    EXPECT_LT(std::abs(field::wrap_angle_rad(r.estimate.theta_rad - r.truth.theta_rad)), 0.05)
        << "t = " << r.t_s;
    EXPECT_GE(r.particles, MrptMclParameters{}.min_particles);
    EXPECT_LE(r.particles, MrptMclParameters{}.max_particles);
  }
  const localization_bench::TrackingFigures t = localization_bench::tracking_figures({&run}, 2.0);
  EXPECT_LT(t.position_rmse_m, 0.04);
  EXPECT_LT(t.heading_rmse_deg, 1.0);
  EXPECT_LT(run.back().particles, MrptMclParameters{}.max_particles);  // KLD shrank the cloud
}

TEST(MrptMcl, TheSameSeedGivesTheSameEstimatesWhateverRanBefore) {
  const Walk walk(2);
  const localization_bench::RunFrames a = walk.run(2);
  Walk(1).run(1);  // leaves MRPT's process-wide generator elsewhere
  const localization_bench::RunFrames b = walk.run(2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); i += 25) {
    EXPECT_EQ(a[i].estimate.x_m, b[i].estimate.x_m);
    EXPECT_EQ(a[i].estimate.theta_rad, b[i].estimate.theta_rad);
    EXPECT_EQ(a[i].particles, b[i].particles);
  }
}

}  // namespace
}  // namespace naoloop::mrpt_mcl
