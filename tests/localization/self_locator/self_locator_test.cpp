// The locator as a process runs it: the odometry's pose since start becomes the motion between
// frames (in the robot frame), a restart of the odometry moves nothing, the GameController places the
// robot, and on the benchmark's simulated walk it tracks the truth (judged here, never read by it).
#include "localization/self_locator/self_locator.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "localization/localization_bench/localization_run.h"

namespace naoloop::self_locator {
namespace {

const field::FieldModel& field_model() {
  static const field::FieldModel model{field::FieldDimensions{}};
  return model;
}

SelfLocatorConfig config(int player = 2) {
  SelfLocatorConfig c;
  c.player = player;
  return c;
}

double distance_m(const field::FieldPose& a, const field::FieldPose& b) {
  return (a.position_m() - b.position_m()).norm();
}

TEST(SelfLocator, TheOdometrysPoseSinceStartMovesTheRobotInItsOwnFrame) {
  SelfLocator locator(field_model(), config(), 3);
  locator.reset_to({{1.0, 0.5, field::kPi / 2}}, {0.01, 0.01, 0.01});
  // The engine had walked before: its pose since start is (2, -1, pi) when the filter starts.
  locator.on_odometry({2.0, -1.0, field::kPi}, false);
  locator.on_frame({});
  EXPECT_LT(distance_m(locator.estimate().pose, {1.0, 0.5, 0.0}), 0.05);  // the first frame: no motion
  // 0.5 m further along the engine's own heading (pi in the odometry frame: -x), i.e. 0.5 m forward.
  locator.on_odometry({1.5, -1.0, field::kPi}, false);
  locator.on_frame({});
  const LocatorEstimate e = locator.estimate();
  EXPECT_LT(distance_m(e.pose, {1.0, 1.0, 0.0}), 0.06);  // forward is +y on the field at theta pi/2
  EXPECT_NEAR(e.pose.theta_rad, field::kPi / 2, 0.05);
  EXPECT_GT(e.particle_count, 0);
}

TEST(SelfLocator, OdometryThatStartsAgainMovesNothing) {
  SelfLocator locator(field_model(), config(), 4);
  locator.reset_to({{0.0, 0.0, 0.0}}, {0.01, 0.01, 0.01});
  locator.on_odometry({3.0, 0.0, 0.0}, false);
  locator.on_frame({});
  locator.on_odometry({0.0, 0.0, 0.0}, true);  // the engine restarted at its origin
  locator.on_frame({});
  EXPECT_LT(distance_m(locator.estimate().pose, {0.0, 0.0, 0.0}), 0.05);
  EXPECT_EQ(locator.counters().odometry_restarts, 1u);
  EXPECT_EQ(locator.counters().frames, 2u);
}

TEST(SelfLocator, TheGameControllerPlacesTheRobotOnItsTouchline) {
  SelfLocator locator(field_model(), config(3), 5);
  EXPECT_EQ(locator.on_game({GamePhase::kInitial, false}), Reset::kInitial);
  const auto starts = initial_touchline_poses(field_model().dimensions(), 3);
  const LocatorEstimate e = locator.estimate();
  EXPECT_LT(std::min(distance_m(e.pose, starts[0]), distance_m(e.pose, starts[1])), 0.3);
  EXPECT_EQ(locator.on_game({GamePhase::kPlaying, true}), std::nullopt);
  EXPECT_EQ(locator.on_game({GamePhase::kPlaying, false}), Reset::kPenaltyReentry);
  const auto reentry = amcl::penalty_reentry_poses(field_model().dimensions());
  const LocatorEstimate r = locator.estimate();
  EXPECT_LT(std::min(distance_m(r.pose, reentry[0]), distance_m(r.pose, reentry[1])), 0.4);
  EXPECT_EQ(locator.counters().initial_resets, 1u);
  EXPECT_EQ(locator.counters().reentry_resets, 1u);
  EXPECT_THROW(SelfLocator(field_model(), config(0), 1), std::invalid_argument);
}

// The benchmark's walk, fed the way the service feeds it: odometry as a pose since start (the
// deltas integrated), each frame's percepts from the robot's believed cameras.
TEST(SelfLocator, TracksTheSimulatedWalkFromOdometrySinceStartAndPercepts) {
  const std::uint64_t seed = 2;
  const auto scenarios = localization_bench::benchmark_scenarios(field_model().dimensions(),
                                                                 localization_bench::quick_durations(), seed);
  const localization_bench::WorldSettings settings;
  const auto& walk = scenarios.front();
  ASSERT_EQ(walk.name, "walk");
  const auto world = localization_bench::simulate_world(walk, localization_bench::Calibration::kCalibrated,
                                                        field_model(), kinematics::NaoModel::load_default(),
                                                        camera::load_default_cameras(), settings, seed);
  const percepts::CalibrationAwareModel model(
      settings.aware, percepts::uncertainty_of(world.offsets, settings.aware.uncalibrated));
  SelfLocator locator(field_model(), config(), seed);
  locator.reset_to({walk.script.start}, {0.1, 0.1, 0.05});
  field::FieldPose since_start{0.5, -0.25, 1.0};  // any origin: only differences move the robot
  double worst_m = 0.0;
  for (std::size_t i = 0; i < world.truth.size(); ++i) {
    if (i > 0) since_start = since_start.moved_by(world.odometry[i]);
    locator.on_odometry(since_start, false);
    std::vector<percepts::Percept> frame;
    for (const auto& v : world.views[i]) {
      for (const auto& f : v.features) {
        if (auto p =
                percepts::percept_from_pixel(f, v.believed, v.id, model, settings.orientation_stddev_rad))
          frame.push_back(*p);
      }
    }
    locator.on_frame(frame);
    if (world.truth[i].t_s > 1.0)
      worst_m = std::max(worst_m, distance_m(locator.estimate().pose, world.truth[i].pose));
  }
  EXPECT_LT(worst_m, 0.15);
  EXPECT_GT(locator.counters().percepts, 100u);
}

}  // namespace
}  // namespace naoloop::self_locator
