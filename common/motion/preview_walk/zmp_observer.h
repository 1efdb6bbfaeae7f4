// The state observer of one axis of the cart-table (cart_table.h) from the robot's two late
// measurements: the CoM from the kinematic chain (the measured joint angles through the robot
// model) and the ZMP from the foot pressure sensors (their centre of pressure). Kajita et al. 2003
// close the preview loop this way; NaoDevils' walk compensates 4 frames of sensor delay.
//
//   model     x(k+1) = A x(k) + B (u(k) + w(k))    w: the model's error as a jerk, std jerk_noise
//   measured  y(k) = H x(k - d) + v(k),  H = [1 0 0; C],  v ~ N(0, diag(com_noise^2, zmp_noise^2))
//             d = delay_cycles: the readings that arrive in cycle k describe cycle k - d
//   gain      L = P H' (H P H' + V)^-1, P the steady-state prior covariance of the filter's
//             Riccati equation  P = A (P - P H' (H P H' + V)^-1 H P) A' + Q,  Q = B B' jerk_noise^2
//
// Delay compensation: the observer keeps its estimates x^(k-d .. k) and the inputs u(k-d .. k-1).
// A reading of cycle k - d corrects the estimate of that cycle,
//   x^(k-d) <- x^(k-d) + L (y - H x^(k-d)),
// and the model carries the correction forward with the inputs actually applied,
//   x^(j+1) = A x^(j) + B u(j),  j = k-d .. k-1,
// so the estimate of now is what the late reading says about then, moved on by what happened
// since. Correcting x^(k) with it directly would pull the state towards where the robot was d
// cycles ago.
//
// Per cycle: the controller's jerk u(k) from state() -> predict(u(k)) -> correct(readings of
// k + 1 - d). Same axis and frame as the cart-table (the walk's ground frame, metres).
#pragma once

#include <Eigen/Core>
#include <deque>

#include "motion/preview_walk/cart_table.h"

namespace naoloop::preview_walk {

struct ObserverSettings {
  double cycle_s = 0.012;        // the control cycle
  double com_height_m = 0.26;    // z_c of the cart-table
  int delay_cycles = 3;          // readings describe this many cycles ago (0..50)
  double com_noise_m = 0.002;    // kinematic CoM: joint encoders and the mass model
  double zmp_noise_m = 0.01;     // FSR centre of pressure: the sensors' noise and their placement
  double jerk_noise_m_s3 = 5.0;  // the model's error per cycle, as a jerk (a push's is hundreds)
};
// Why 5 m/s^3: it sets how far the estimate trusts the readings over the model. On a walk in place
// with these readings three cycles late it keeps the CoM estimate within 2 mm RMS through a push,
// forgets a 5 cm wrong start within 0.5 s and absorbs a 0.1 m/s push fed back to the preview
// controller within a second; 3 m/s^3 or less is too slow for either. The price: the readings' noise
// passed into the controller doubles the ZMP's RMS distance from its reference on that walk (1.4 ->
// 2.8 cm; 1 m/s^3: 1.9 cm). The test measures all four.

struct ObserverGain {
  Eigen::Matrix<double, 3, 2> gain;  // L
  Eigen::Matrix3d prior_covariance;  // P
  int riccati_iterations = 0;
};

// Throws std::invalid_argument naming the setting that is not a positive finite number (noises,
// cycle, height) or a delay outside 0..50; std::runtime_error if the iteration does not converge.
ObserverGain solve_observer_gain(const ObserverSettings& settings);

class ZmpObserver {
 public:
  explicit ZmpObserver(const ObserverSettings& settings);

  // The model's step with the jerk the controller applied this cycle.
  void predict(double jerk_m_s3);
  // The readings that arrived now (of the cycle delay_cycles ago). Throws std::invalid_argument for
  // a reading that is not finite (nothing is changed).
  void correct(double com_m, double zmp_m);
  // The estimate of now: [c, c', c''].
  const Eigen::Vector3d& state() const { return estimates_.back(); }
  double zmp_m() const { return (model_.C * state()).value(); }
  // Starts again from `state`, every remembered cycle at it.
  void reset(const Eigen::Vector3d& state);
  const ObserverGain& gain() const { return gain_; }

 private:
  CartTable model_;
  ObserverGain gain_;
  int delay_cycles_;
  std::deque<Eigen::Vector3d> estimates_;  // x^(k-d .. k), oldest first
  std::deque<double> inputs_;              // u(k-d .. k-1)
};

}  // namespace naoloop::preview_walk
