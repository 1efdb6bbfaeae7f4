// The ZMP observer (zmp_observer.h): the filter's Riccati equation solved and its error dynamics
// stable; on a simulated axis whose readings arrive three cycles late with noise, the delay-
// compensated estimate is closer to the truth than the raw reading and than an observer that
// ignores the delay; a wrong start is forgotten; fed back to the preview controller it brings the
// ZMP back onto its reference after a push, where the controller on its own model never notices;
// bad settings and readings are refused by name.
#include "motion/preview_walk/zmp_observer.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "motion/preview_walk/preview_controller.h"

namespace naoloop::preview_walk {
namespace {

constexpr double kCycleS = 0.012;
constexpr int kDelay = 3;

// The lateral ZMP of a walk in place: both feet until 1 s, then 0.4 s steps at +-5 cm.
double zmp_ref_m(double t_s) {
  if (t_s < 1.0) return 0.0;
  return static_cast<int>(std::floor((t_s - 1.0) / 0.4)) % 2 == 0 ? 0.05 : -0.05;
}

std::vector<double> window(std::size_t n, int k) {
  std::vector<double> refs(n + 1);
  for (std::size_t j = 0; j < refs.size(); ++j) refs[j] = zmp_ref_m((k + static_cast<int>(j)) * kCycleS);
  return refs;
}

// One axis of a robot: the true cart-table and its readings, which arrive `delay` cycles late with
// seeded noise (2 mm on the kinematic CoM, 1 cm on the pressure ZMP).
struct RobotAxis {
  CartTable model = make_cart_table(kCycleS, 0.26);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  std::deque<Eigen::Vector2d> readings;
  std::mt19937 rng{7};
  std::normal_distribution<double> com_noise{0.0, 0.002}, zmp_noise{0.0, 0.01};

  double zmp_m() const { return (model.C * x).value(); }
  void step(double jerk_m_s3) { x = model.A * x + model.B * jerk_m_s3; }
  // The readings that arrive now: those of the cycle `delay` ago (the first cycles repeat the first).
  Eigen::Vector2d arriving(int delay) {
    readings.push_back({x(0) + com_noise(rng), zmp_m() + zmp_noise(rng)});
    while (static_cast<int>(readings.size()) > delay + 1) readings.pop_front();
    return readings.front();
  }
};

TEST(ZmpObserver, TheFiltersRiccatiSolutionSolvesItsEquationAndItsErrorDies) {
  const ObserverSettings s;
  const ObserverGain g = solve_observer_gain(s);
  const CartTable m = make_cart_table(s.cycle_s, s.com_height_m);
  Eigen::Matrix<double, 2, 3> h;
  h.row(0) << 1.0, 0.0, 0.0;
  h.row(1) = m.C;
  const Eigen::Matrix3d q = m.B * m.B.transpose() * (s.jerk_noise_m_s3 * s.jerk_noise_m_s3);
  const Eigen::Matrix2d v =
      Eigen::Vector2d(s.com_noise_m * s.com_noise_m, s.zmp_noise_m * s.zmp_noise_m).asDiagonal();
  const Eigen::Matrix3d& p = g.prior_covariance;
  const Eigen::Matrix3d rhs =
      m.A * (p - p * h.transpose() * (h * p * h.transpose() + v).inverse() * h * p) * m.A.transpose() + q;
  EXPECT_LT((rhs - p).cwiseAbs().maxCoeff() / p.cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::Matrix3d error_dynamics = m.A * (Eigen::Matrix3d::Identity() - g.gain * h);
  const double radius = error_dynamics.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LT(radius, 1.0);
  EXPECT_GT(radius, 0.5) << "a gain this strong would trust the noisy readings over the model";
}

// RMS over 2..6 s of the CoM position error of: the delay-compensated observer, an observer that
// takes the late readings as if they were of now, and the raw late kinematic reading.
struct EstimateErrors {
  double compensated_m = 0, naive_m = 0, raw_m = 0;
};

EstimateErrors walk_in_place_errors() {
  const PreviewSettings ps;
  PreviewController planner(ps, solve_preview_gains(ps));  // the jerks of a walk
  ObserverSettings os;
  ZmpObserver compensated(os);
  os.delay_cycles = 0;
  ZmpObserver naive(os);
  RobotAxis robot;
  EstimateErrors e;
  int counted = 0;
  for (int k = 0; k < static_cast<int>(6.0 / kCycleS); ++k) {
    const double jerk = planner.step(window(planner.preview_length(), k));
    robot.step(jerk + (k == static_cast<int>(2.5 / kCycleS) ? 400.0 : 0.0));  // a push at 2.5 s
    compensated.predict(jerk);
    naive.predict(jerk);
    const Eigen::Vector2d y = robot.arriving(kDelay);
    compensated.correct(y(0), y(1));
    naive.correct(y(0), y(1));
    if (k * kCycleS < 2.0) continue;
    const auto sq = [](double v) { return v * v; };
    e.compensated_m += sq(compensated.state()(0) - robot.x(0));
    e.naive_m += sq(naive.state()(0) - robot.x(0));
    e.raw_m += sq(y(0) - robot.x(0));
    ++counted;
  }
  e.compensated_m = std::sqrt(e.compensated_m / counted);
  e.naive_m = std::sqrt(e.naive_m / counted);
  e.raw_m = std::sqrt(e.raw_m / counted);
  return e;
}

TEST(ZmpObserver, CompensatingTheDelayBeatsTheRawReadingAndTheObserverThatIgnoresIt) {
  const EstimateErrors e = walk_in_place_errors();
  EXPECT_LT(e.compensated_m, 0.7 * e.raw_m) << "raw " << e.raw_m << " m";
  EXPECT_LT(e.compensated_m, 0.7 * e.naive_m) << "naive " << e.naive_m << " m";
  EXPECT_LT(e.compensated_m, 0.002);
}

TEST(ZmpObserver, AWrongStartIsForgottenWithinHalfASecond) {
  ZmpObserver observer{ObserverSettings{}};
  observer.reset(Eigen::Vector3d(0.05, 0.0, 0.0));  // 5 cm off; the robot stands at 0
  RobotAxis robot;
  for (int k = 0; k < static_cast<int>(0.5 / kCycleS); ++k) {
    observer.predict(0.0);
    const Eigen::Vector2d y = robot.arriving(kDelay);
    observer.correct(y(0), y(1));
  }
  EXPECT_LT(std::abs(observer.state()(0)), 0.005);
  EXPECT_LT(std::abs(observer.state()(1)), 0.02);
}

// The true ZMP's RMS distance from its reference over 4..7 s after a push of push_mps at 3 s, with
// the preview controller driven by its own model (open loop) or by the observer's estimate each cycle.
double zmp_error_after_push_m(bool with_observer, double push_mps) {
  const PreviewSettings ps;
  PreviewController controller(ps, solve_preview_gains(ps));
  ZmpObserver observer{ObserverSettings{}};
  RobotAxis robot;
  double sum = 0.0;
  int counted = 0;
  for (int k = 0; k < static_cast<int>(7.0 / kCycleS); ++k) {
    if (with_observer) controller.set_state(observer.state());
    const auto refs = window(controller.preview_length(), k);
    const double jerk = controller.step(refs);
    robot.step(jerk);
    if (k == static_cast<int>(3.0 / kCycleS)) robot.x(1) += push_mps;
    observer.predict(jerk);
    const Eigen::Vector2d y = robot.arriving(kDelay);
    observer.correct(y(0), y(1));
    if (k * kCycleS < 4.0) continue;
    sum += (robot.zmp_m() - refs[0]) * (robot.zmp_m() - refs[0]);
    ++counted;
  }
  return std::sqrt(sum / counted);
}

TEST(ZmpObserver, FedBackItBringsTheZmpBackAfterAPushWhereTheOpenLoopNeverNotices) {
  // Without a push the ZMP leaves its reference where the reference jumps from foot to foot; the
  // closed loop adds what the readings' noise passes through the estimate (the price of the jerk
  // noise setting: 1.4 -> 2.8 cm RMS with the defaults).
  const double open_unpushed = zmp_error_after_push_m(false, 0.0);
  const double closed_unpushed = zmp_error_after_push_m(true, 0.0);
  EXPECT_LT(closed_unpushed, 2.5 * open_unpushed);
  // A push of 0.1 m/s: absorbed by the closed loop within the second before the window, the open
  // loop's CoM runs away with it.
  EXPECT_LT(zmp_error_after_push_m(true, 0.1), 1.1 * closed_unpushed) << "closed loop, pushed";
  EXPECT_GT(zmp_error_after_push_m(false, 0.1), 10.0 * open_unpushed) << "open loop, pushed";
}

TEST(ZmpObserver, RefusesBadSettingsAndReadingsByName) {
  const auto refused = [](ObserverSettings s, const std::string& name) {
    try {
      solve_observer_gain(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(name) != std::string::npos;
    }
    return false;
  };
  ObserverSettings s;
  s.com_noise_m = 0.0;
  EXPECT_TRUE(refused(s, "com_noise_m"));
  s = {};
  s.zmp_noise_m = std::nan("");
  EXPECT_TRUE(refused(s, "zmp_noise_m"));
  s = {};
  s.jerk_noise_m_s3 = -1.0;
  EXPECT_TRUE(refused(s, "jerk_noise_m_s3"));
  s = {};
  s.delay_cycles = 51;
  EXPECT_TRUE(refused(s, "delay_cycles"));
  ZmpObserver observer{ObserverSettings{}};
  observer.predict(1.0);
  const Eigen::Vector3d before = observer.state();
  EXPECT_THROW(observer.correct(std::nan(""), 0.0), std::invalid_argument);
  EXPECT_EQ(observer.state(), before);
}

}  // namespace
}  // namespace naoloop::preview_walk
