// The walking engine and the balance controllers closing the loop on the physics-simulated NAO in one
// process (no DDS): it stands, walks in place, walks 2 m forward, walks sideways and turns, and kicks
// with either foot, without falling.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/walk/closed_loop.h"

namespace naoloop::walk::testing {
namespace {

class ClosedLoop : public ::testing::TestWithParam<std::string> {
 protected:
  ClosedLoopOptions options() const {
    ClosedLoopOptions o;
    o.controller = GetParam();
    return o;
  }
};

TEST_P(ClosedLoop, StandsTenSeconds) {
  const ClosedLoopResult r = run_closed_loop({{stand_request(), 10.0}}, options());
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  EXPECT_LT(r.max_tilt_rad, 0.2);
  EXPECT_LT(std::abs(r.distance_m), 0.02);
  EXPECT_EQ(r.steps, 0u);
}

TEST_P(ClosedLoop, WalksInPlaceTenSeconds) {
  const ClosedLoopResult r = run_closed_loop({{stand_request(), 1.5}, {walk_request(0), 10.0}}, options());
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  EXPECT_NEAR(r.mean_step_s, 0.25, 0.03);  // the FSR switch keeps the period near T
  EXPECT_GT(r.steps, 30u);
  EXPECT_GT(r.max_sole_height_m, 0.01);  // the feet do leave the floor
  EXPECT_LT(std::abs(r.distance_m), 0.5);
  EXPECT_EQ(r.clamped_cycles, 0);
}

TEST_P(ClosedLoop, WalksTwoMetresForward) {
  const double speed_mps = 0.2;
  const ClosedLoopResult r =
      run_closed_loop({{stand_request(), 1.5}, {walk_request(speed_mps), 2.0 / speed_mps + 6.0}}, options());
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  EXPECT_GT(r.distance_m, 2.0);
  EXPECT_LT(std::abs(r.heading_change_rad), 0.5);
}

TEST_P(ClosedLoop, WalksThirtySecondsAtTheMaxForwardSpeed) {
  // The shipped max_forward_mps (0.3) with torso_p; without feedback 0.25: since the soles resist a twist
  // (condim 6) the open-loop gait falls at 0.3 m/s after about 8 s (it held 30 s on feet that slipped in
  // yaw, condim 3). The gait drifts in heading (up to about 1 rad in 30 s at this speed).
  const ClosedLoopOptions o = options();
  const double speed_mps = GetParam() == "none" ? 0.25 : o.parameters.max_forward_mps;
  const ClosedLoopResult r = run_closed_loop({{stand_request(), 1.5}, {walk_request(speed_mps), 30.0}}, o);
  EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
  EXPECT_GT(r.distance_m, 0.6 * speed_mps * 30.0);
  EXPECT_LT(std::abs(r.heading_change_rad), 1.3);
}

TEST_P(ClosedLoop, WalksSidewaysAndTurns) {
  const ClosedLoopResult left =
      run_closed_loop({{stand_request(), 1.5}, {walk_request(0, 0.1), 6.0}}, options());
  EXPECT_FALSE(left.fell) << "at " << left.fell_at_s << " s";
  EXPECT_GT(left.lateral_m, 0.3);
  const ClosedLoopResult turn =
      run_closed_loop({{stand_request(), 1.5}, {walk_request(0, 0, 0.5), 6.0}}, options());
  EXPECT_FALSE(turn.fell) << "at " << turn.fell_at_s << " s";
  EXPECT_GT(turn.heading_change_rad, 1.5);
}

TEST_P(ClosedLoop, KicksWithEitherFootAndStaysUp) {
  const WalkParameters p = load_walk_parameters();
  for (const auto foot : {WalkRequest::KickFoot::kLeft, WalkRequest::KickFoot::kRight}) {
    const ClosedLoopResult r =
        run_closed_loop({{stand_request(), 1.5}, {kick_request(foot), p.kick.total_s() + 2.0}}, options());
    EXPECT_FALSE(r.fell) << "at " << r.fell_at_s << " s";
    EXPECT_GT(r.max_sole_height_m, 0.5 * p.kick.lift_height_m);
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, ClosedLoop, ::testing::Values("none", "torso_p"));

}  // namespace
}  // namespace naoloop::walk::testing
