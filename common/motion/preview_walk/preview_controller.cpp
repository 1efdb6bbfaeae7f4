#include "motion/preview_walk/preview_controller.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naoloop::preview_walk {
namespace {

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string("preview control: ") + name + " must be a positive number, not " +
                                std::to_string(value));
}

struct Augmented {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
  Eigen::Matrix4d Q;
  double R = 0.0;
};

Augmented augmented_system(const CartTable& m, const PreviewSettings& s) {
  Augmented a;
  a.A.setZero();
  a.A(0, 0) = 1.0;
  a.A.block<1, 3>(0, 1) = m.C * m.A;
  a.A.block<3, 3>(1, 1) = m.A;
  a.B(0) = (m.C * m.B).value();
  a.B.tail<3>() = m.B;
  a.Q.setZero();
  a.Q(0, 0) = s.zmp_error_weight;
  a.R = s.jerk_weight;
  return a;
}

// P of the discrete algebraic Riccati equation, by fixed-point iteration from Q.
Eigen::Matrix4d solve_riccati(const Augmented& a, int* iterations) {
  Eigen::Matrix4d p = a.Q;
  constexpr int kMaxIterations = 200000;
  for (int i = 1; i <= kMaxIterations; ++i) {
    const double gain_denominator = a.R + a.B.dot(p * a.B);
    const Eigen::RowVector4d pb_t = (p * a.B).transpose();
    const Eigen::Matrix4d next =
        a.A.transpose() * p * a.A - (a.A.transpose() * p * a.B) * (pb_t * a.A) / gain_denominator + a.Q;
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = 0.5 * (next + next.transpose());  // symmetric by construction; rounding is not
    if (change <= 1e-13 * (1.0 + p.cwiseAbs().maxCoeff())) {
      *iterations = i;
      return p;
    }
  }
  throw std::runtime_error("preview control: the Riccati equation did not converge in " +
                           std::to_string(kMaxIterations) + " iterations");
}

}  // namespace

PreviewGains solve_preview_gains(const PreviewSettings& s) {
  require_positive(s.cycle_s, "cycle_s");
  require_positive(s.com_height_m, "com_height_m");
  require_positive(s.preview_s, "preview_s");
  require_positive(s.zmp_error_weight, "zmp_error_weight");
  require_positive(s.jerk_weight, "jerk_weight");
  if (s.preview_s < s.cycle_s)
    throw std::invalid_argument("preview control: preview_s is shorter than one cycle");
  const Augmented a = augmented_system(make_cart_table(s.cycle_s, s.com_height_m), s);
  PreviewGains g;
  g.riccati = solve_riccati(a, &g.riccati_iterations);
  const double denominator = a.R + a.B.dot(g.riccati * a.B);
  const Eigen::RowVector4d k = (a.B.transpose() * g.riccati * a.A) / denominator;
  g.integral = k(0);
  g.state = k.tail<3>();
  g.closed_loop = a.A - a.B * k;
  const auto n = static_cast<std::size_t>(std::lround(s.preview_s / s.cycle_s));
  g.preview.resize(n);
  g.preview[0] = -g.integral;
  Eigen::Vector4d x = -g.closed_loop.transpose() * g.riccati * Eigen::Vector4d::UnitX();
  for (std::size_t j = 1; j < n; ++j) {
    g.preview[j] = a.B.dot(x) / denominator;
    x = g.closed_loop.transpose() * x;
  }
  return g;
}

PreviewController::PreviewController(const PreviewSettings& settings, const PreviewGains& gains)
    : model_(make_cart_table(settings.cycle_s, settings.com_height_m)), gains_(gains) {}

double PreviewController::step(const std::vector<double>& zmp_ref_m) {
  const std::size_t n = gains_.preview.size();
  if (zmp_ref_m.size() != n + 1)
    throw std::invalid_argument("preview control: " + std::to_string(zmp_ref_m.size()) +
                                " ZMP references given, " + std::to_string(n + 1) + " needed (now and " +
                                std::to_string(n) + " ahead)");
  error_sum_m_ += zmp_m() - zmp_ref_m[0];
  double preview_term = 0.0;
  for (std::size_t j = 0; j < n; ++j) preview_term += gains_.preview[j] * zmp_ref_m[j + 1];
  const double jerk = -gains_.integral * error_sum_m_ - (gains_.state * x_).value() - preview_term;
  x_ = model_.A * x_ + model_.B * jerk;
  return jerk;
}

void PreviewController::reset(const Eigen::Vector3d& state) {
  x_ = state;
  error_sum_m_ = 0.0;
}

}  // namespace naoloop::preview_walk
