#include "motion/preview_walk/zmp_observer.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naoloop::preview_walk {
namespace {

constexpr int kMaxDelayCycles = 50;

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string("ZMP observer: ") + name + " must be a positive number, not " +
                                std::to_string(value));
}

Eigen::Matrix<double, 2, 3> measurement_matrix(const CartTable& m) {
  Eigen::Matrix<double, 2, 3> h;
  h.row(0) << 1.0, 0.0, 0.0;
  h.row(1) = m.C;
  return h;
}

}  // namespace

ObserverGain solve_observer_gain(const ObserverSettings& s) {
  require_positive(s.cycle_s, "cycle_s");
  require_positive(s.com_height_m, "com_height_m");
  require_positive(s.com_noise_m, "com_noise_m");
  require_positive(s.zmp_noise_m, "zmp_noise_m");
  require_positive(s.jerk_noise_m_s3, "jerk_noise_m_s3");
  if (s.delay_cycles < 0 || s.delay_cycles > kMaxDelayCycles)
    throw std::invalid_argument("ZMP observer: delay_cycles must be 0.." + std::to_string(kMaxDelayCycles) +
                                ", not " + std::to_string(s.delay_cycles));
  const CartTable m = make_cart_table(s.cycle_s, s.com_height_m);
  const Eigen::Matrix<double, 2, 3> h = measurement_matrix(m);
  const Eigen::Matrix3d q = m.B * m.B.transpose() * (s.jerk_noise_m_s3 * s.jerk_noise_m_s3);
  Eigen::Matrix2d v = Eigen::Matrix2d::Zero();
  v(0, 0) = s.com_noise_m * s.com_noise_m;
  v(1, 1) = s.zmp_noise_m * s.zmp_noise_m;

  ObserverGain g;
  Eigen::Matrix3d p = q;
  constexpr int kMaxIterations = 200000;
  for (int i = 1; i <= kMaxIterations; ++i) {
    const Eigen::Matrix2d innovation = h * p * h.transpose() + v;
    const Eigen::Matrix3d posterior = p - p * h.transpose() * innovation.inverse() * h * p;
    Eigen::Matrix3d next = m.A * posterior * m.A.transpose() + q;
    next = 0.5 * (next + next.transpose());
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = next;
    if (change <= 1e-13 * p.cwiseAbs().maxCoeff()) {
      g.riccati_iterations = i;
      g.prior_covariance = p;
      g.gain = p * h.transpose() * (h * p * h.transpose() + v).inverse();
      return g;
    }
  }
  throw std::runtime_error("ZMP observer: the filter's Riccati equation did not converge in " +
                           std::to_string(kMaxIterations) + " iterations");
}

ZmpObserver::ZmpObserver(const ObserverSettings& settings)
    : model_(make_cart_table(settings.cycle_s, settings.com_height_m)),
      gain_(solve_observer_gain(settings)),
      delay_cycles_(settings.delay_cycles) {
  reset(Eigen::Vector3d::Zero());
}

void ZmpObserver::predict(double jerk_m_s3) {
  estimates_.push_back(model_.A * estimates_.back() + model_.B * jerk_m_s3);
  inputs_.push_back(jerk_m_s3);
  if (static_cast<int>(inputs_.size()) > delay_cycles_) {
    estimates_.pop_front();
    inputs_.pop_front();
  }
}

void ZmpObserver::correct(double com_m, double zmp_m) {
  if (!std::isfinite(com_m) || !std::isfinite(zmp_m))
    throw std::invalid_argument("ZMP observer: a reading is not a number (CoM " + std::to_string(com_m) +
                                " m, ZMP " + std::to_string(zmp_m) + " m)");
  const Eigen::Matrix<double, 2, 3> h = measurement_matrix(model_);
  Eigen::Vector3d& then = estimates_.front();  // the cycle the readings describe
  then += gain_.gain * (Eigen::Vector2d(com_m, zmp_m) - h * then);
  for (std::size_t j = 0; j < inputs_.size(); ++j)
    estimates_[j + 1] = model_.A * estimates_[j] + model_.B * inputs_[j];
}

void ZmpObserver::reset(const Eigen::Vector3d& state) {
  estimates_.assign(static_cast<std::size_t>(delay_cycles_) + 1, state);
  inputs_.assign(static_cast<std::size_t>(delay_cycles_), 0.0);
}

}  // namespace naoloop::preview_walk
