// The ZMP preview controller (preview_controller.h): the Riccati equation solved, a stable closed
// loop, gains that die out within the preview, a footstep reference tracked, the integral action
// removing the offset a wrong CoM height leaves, bad settings refused by name.
#include "motion/preview_walk/preview_controller.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace naoloop::preview_walk {
namespace {

// The lateral ZMP of a walk in place: 1 s on both feet at 0, then 0.4 s steps alternating between
// the feet at +-foot_y_m, the ZMP crossing over in a double support of 0.08 s, then back to 0 at
// `stop_s`.
double lateral_zmp_ref_m(double t_s, double foot_y_m = 0.05, double stop_s = 5.0) {
  constexpr double kStepS = 0.4;
  constexpr double kDoubleSupportS = 0.08;
  if (t_s < 1.0 - kDoubleSupportS || t_s >= stop_s) return 0.0;
  const auto side = [&](int step) { return step < 0 ? 0.0 : (step % 2 == 0 ? foot_y_m : -foot_y_m); };
  const int step = static_cast<int>(std::floor((t_s - 1.0) / kStepS));
  const double into_step_s = t_s - 1.0 - (step + 1) * kStepS + kDoubleSupportS;  // > 0: crossing to the next
  if (into_step_s > 0.0) return side(step) + (side(step + 1) - side(step)) * into_step_s / kDoubleSupportS;
  return side(step);
}

std::vector<double> window(const PreviewController& c, double cycle_s, int k) {
  std::vector<double> refs(c.preview_length() + 1);
  for (std::size_t j = 0; j < refs.size(); ++j)
    refs[j] = lateral_zmp_ref_m((k + static_cast<int>(j)) * cycle_s);
  return refs;
}

TEST(PreviewController, TheRiccatiSolutionSolvesItsEquation) {
  const PreviewSettings s;
  const PreviewGains g = solve_preview_gains(s);
  const CartTable m = make_cart_table(s.cycle_s, s.com_height_m);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a(0, 0) = 1.0;
  a.block<1, 3>(0, 1) = m.C * m.A;
  a.block<3, 3>(1, 1) = m.A;
  Eigen::Vector4d b;
  b << (m.C * m.B).value(), m.B;
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = s.zmp_error_weight;
  const Eigen::Matrix4d& p = g.riccati;
  const Eigen::Matrix4d rhs =
      a.transpose() * p * a -
      (a.transpose() * p * b) * (b.transpose() * p * a) / (s.jerk_weight + b.dot(p * b)) + q;
  EXPECT_LT((rhs - p).cwiseAbs().maxCoeff() / p.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(g.riccati_iterations, 1);
}

TEST(PreviewController, TheClosedLoopIsStable) {
  const PreviewGains g = solve_preview_gains(PreviewSettings{});
  const Eigen::EigenSolver<Eigen::Matrix4d> eigen(g.closed_loop);
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(eigen.eigenvalues()(i)), 1.0) << eigen.eigenvalues()(i);
}

// The share of the preview's whole weight (the gains of a 3 s preview) beyond the first `preview_s`.
double weight_beyond(double preview_s) {
  PreviewSettings long_preview;
  long_preview.preview_s = 3.0;
  const PreviewGains g = solve_preview_gains(long_preview);
  double all = 0.0;
  double beyond = 0.0;
  for (std::size_t j = 0; j < g.preview.size(); ++j) {
    all += g.preview[j];
    if ((j + 1) * long_preview.cycle_s > preview_s + 1e-9) beyond += g.preview[j];
  }
  return beyond / all;
}

TEST(PreviewController, TheGainsBeyondTheDefaultPreviewCarryNextToNothing) {
  const PreviewSettings s;
  const PreviewGains g = solve_preview_gains(s);
  ASSERT_EQ(g.preview.size(), 100u);  // 1.2 s at 12 ms
  double sum = 0.0;
  for (double gd : g.preview) sum += gd;
  EXPECT_NEAR(sum, -g.state(0), 1e-3 * g.state(0)) << "a constant reference: the CoM at rest above the ZMP";
  EXPECT_LT(weight_beyond(1.2), 1e-3);
  EXPECT_GT(weight_beyond(0.3), 0.1) << "a quarter of the preview misses much of the next step";
}

TEST(PreviewController, TheZmpFollowsAFootstepReferenceWithinMillimetres) {
  const PreviewSettings s;
  PreviewController c(s, solve_preview_gains(s));
  double squared_error_m2 = 0.0;
  int walking_cycles = 0;
  double max_com_m = 0.0;
  for (int k = 0; k < static_cast<int>(7.0 / s.cycle_s); ++k) {
    const double t = k * s.cycle_s;
    const double error = c.zmp_m() - lateral_zmp_ref_m(t);
    if (t >= 1.0 && t < 5.0) {
      squared_error_m2 += error * error;
      ++walking_cycles;
    }
    max_com_m = std::max(max_com_m, std::abs(c.state()(0)));
    c.step(window(c, s.cycle_s, k));
  }
  const double rms_mm = 1e3 * std::sqrt(squared_error_m2 / walking_cycles);
  EXPECT_LT(rms_mm, 5.0);  // 3.1 mm: the ZMP lags where it crosses between the feet
  EXPECT_LT(max_com_m, 0.05) << "the CoM sways less than the feet are apart";
  EXPECT_GT(max_com_m, 0.005) << "and it does sway";
  EXPECT_NEAR(c.zmp_m(), 0.0, 1e-3) << "two seconds after the last step the ZMP is back at 0";
  std::cout << "ZMP tracking RMS " << rms_mm << " mm over " << walking_cycles << " walking cycles; CoM sway "
            << 1e3 * max_com_m << " mm\n";
}

TEST(PreviewController, TheIntegralRemovesTheOffsetOfAWrongCoMHeight) {
  PreviewSettings designed;  // 0.26 m
  const PreviewGains gains = solve_preview_gains(designed);
  // The controller integrates the ZMP error it measures on the real cart (0.30 m high): the
  // controller's state is the real cart's, its gains are the designed model's.
  const CartTable real = make_cart_table(designed.cycle_s, 0.30);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double error_sum = 0.0;
  const double target_m = 0.03;
  for (int k = 0; k < static_cast<int>(6.0 / designed.cycle_s); ++k) {
    const double p = (real.C * x).value();
    error_sum += p - target_m;
    double preview = 0.0;
    for (double gd : gains.preview) preview += gd * target_m;
    const double jerk = -gains.integral * error_sum - (gains.state * x).value() - preview;
    x = real.A * x + real.B * jerk;
  }
  EXPECT_NEAR((real.C * x).value(), target_m, 1e-4);
  EXPECT_NEAR(x(0), target_m, 1e-4) << "at rest, the CoM above the ZMP";
}

TEST(PreviewController, BadSettingsAreRefusedNamingTheSetting) {
  const auto refusal = [](PreviewSettings s) -> std::string {
    try {
      solve_preview_gains(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  PreviewSettings s;
  s.cycle_s = 0.0;
  EXPECT_NE(refusal(s).find("cycle"), std::string::npos);
  s = PreviewSettings{};
  s.com_height_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(s).find("com_height_m"), std::string::npos);
  s = PreviewSettings{};
  s.jerk_weight = -1.0;
  EXPECT_NE(refusal(s).find("jerk_weight"), std::string::npos);
  s = PreviewSettings{};
  s.preview_s = 0.005;
  EXPECT_NE(refusal(s).find("shorter than one cycle"), std::string::npos);
  PreviewController c(PreviewSettings{}, solve_preview_gains(PreviewSettings{}));
  EXPECT_THROW(c.step(std::vector<double>(3, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::preview_walk
