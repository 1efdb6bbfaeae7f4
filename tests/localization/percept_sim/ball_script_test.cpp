// The benchmark's ball: it lies at the centre mark until the first kick, rolls to a spot inside the
// field, and the teammates' ball is the true one with their error, kept for a message period.
#include "localization/percept_sim/ball_script.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoloop::percept_sim {
namespace {

std::vector<double> times(double duration_s, double dt_s) {
  std::vector<double> t;
  for (int i = 0; i * dt_s < duration_s; ++i) t.push_back(i * dt_s);
  return t;
}

TEST(BallScript, LiesStillRollsAfterEachKickAndStaysInsideTheField) {
  const field::FieldDimensions f;
  BallScriptParameters p;
  const std::vector<BallSample> balls = simulate_ball(times(60.0, 0.1), f, p, 1);
  ASSERT_EQ(balls.size(), 600u);
  EXPECT_EQ(balls[0].true_position_m, Eigen::Vector2d::Zero());
  EXPECT_EQ(balls[79].true_position_m, Eigen::Vector2d::Zero());  // t = 7.9 s, before the first kick
  int moved = 0;
  for (std::size_t i = 1; i < balls.size(); ++i) {
    const double step_m = (balls[i].true_position_m - balls[i - 1].true_position_m).norm();
    EXPECT_LE(step_m, p.roll_speed_mps * 0.1 + 1e-9) << "i = " << i;
    moved += step_m > 0.0;
    EXPECT_LE(std::abs(balls[i].true_position_m.x()), f.half_length_m());
    EXPECT_LE(std::abs(balls[i].true_position_m.y()), f.half_width_m());
  }
  EXPECT_GT(moved, 20);
  EXPECT_LT(moved, 400);  // it lies still most of the time
}

TEST(BallScript, TheTeammatesBallIsTheTrueOneWithTheirErrorForAMessagePeriod) {
  const field::FieldDimensions f;
  BallScriptParameters p;
  p.kick_period_s = 1000.0;  // a ball that lies still at the centre mark
  const std::vector<BallSample> balls = simulate_ball(times(200.0, 0.1), f, p, 2);
  int messages = 0, seen = 0;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    if (i % 10 == 0) {
      ++messages;
      if (balls[i].team) {
        ++seen;
        sum_sq += balls[i].team->position_m.squaredNorm();
        EXPECT_DOUBLE_EQ(balls[i].team->stddev_m, p.team_ball_stddev_m);
      }
    } else if (balls[i].team) {
      ASSERT_TRUE(balls[i - 1].team);
      EXPECT_EQ(balls[i].team->position_m, balls[i - 1].team->position_m);  // kept until the next
    } else {
      EXPECT_FALSE(balls[i - 1].team);
    }
  }
  EXPECT_EQ(messages, 200);
  EXPECT_NEAR(static_cast<double>(seen) / messages, p.team_seen_probability, 0.1);
  // Two axes of sigma^2 each.
  EXPECT_NEAR(sum_sq / seen, 2 * p.team_ball_stddev_m * p.team_ball_stddev_m, 0.03);
}

TEST(BallScript, BadParametersAreRefused) {
  BallScriptParameters p;
  p.roll_speed_mps = 0.0;
  EXPECT_THROW(simulate_ball({0.0}, {}, p, 1), std::invalid_argument);
  p = {};
  p.team_seen_probability = 1.5;
  EXPECT_THROW(simulate_ball({0.0}, {}, p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::percept_sim
