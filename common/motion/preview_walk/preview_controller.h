// ZMP preview control with integral action (Katayama et al. 1985, as Kajita et al. 2003 apply it
// to walking) on the cart-table model of cart_table.h, one horizontal axis at a time.
//
// Incremental form: e(k) = p(k) - p_ref(k), dx(k) = x(k) - x(k-1), du(k) = u(k) - u(k-1);
//   X(k) = [e(k); dx(k)],  X(k+1) = At X(k) + Bt du(k) - [1; 0] dp_ref(k+1)
//   At = [1 C A; 0 A],  Bt = [C B; B]
// minimising sum of  Qe e(k)^2 + R du(k)^2  (no weight on dx) over an infinite horizon. P solves the
// discrete algebraic Riccati equation
//   P = At' P At - At' P Bt (R + Bt' P Bt)^-1 Bt' P At + Q,   Q = diag(Qe, 0, 0, 0)
// and, with K = (R + Bt' P Bt)^-1 Bt' P At = [G_I, G_x] and Ac = At - Bt K,
//   G_d(1) = -G_I,  X(1) = -Ac' P [1; 0],  G_d(j) = (R + Bt' P Bt)^-1 Bt' X(j-1),  X(j) = Ac' X(j-1).
// The controller then applies, each cycle,
//   u(k) = -G_I sum_{i<=k} e(i) - G_x x(k) - sum_{j=1..N} G_d(j) p_ref(k+j)
// with N = preview_s / cycle_s future references.
//
// For a constant reference the preview gains sum to -G_x(0), so the CoM comes to rest above the
// ZMP. Defaults and why: Qe = 1, R = 1e-6 (Kajita 2003's weights); a preview of 1.2 s (NaoDevils'
// walk). For the NAO's CoM height of 0.26 m at 12 ms the gains decay by 0.93 per cycle: the gains
// beyond 1.2 s carry 0.07 % of the preview's whole weight (beyond 0.3 s, 17 %; the test checks
// both), so a longer preview changes nothing a robot could feel and a shorter one misses the
// next step.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "motion/preview_walk/cart_table.h"

namespace naoloop::preview_walk {

struct PreviewSettings {
  double cycle_s = 0.012;         // the robot's control cycle (LoLA: 12 ms)
  double com_height_m = 0.26;     // z_c, the CoM's height above the floor while walking
  double preview_s = 1.2;         // how far ahead the ZMP reference is known
  double zmp_error_weight = 1.0;  // Qe
  double jerk_weight = 1e-6;      // R (on the change of jerk per cycle)
};

struct PreviewGains {
  double integral = 0.0;        // G_I
  Eigen::RowVector3d state;     // G_x
  std::vector<double> preview;  // G_d(1..N)
  Eigen::Matrix4d riccati;      // P
  Eigen::Matrix4d closed_loop;  // Ac
  int riccati_iterations = 0;
};

// Solves the Riccati equation (fixed-point iteration to a relative change below 1e-13) and derives
// the gains. Throws std::invalid_argument naming a setting that is not a positive finite number (or
// a preview shorter than one cycle), std::runtime_error if the iteration does not converge.
PreviewGains solve_preview_gains(const PreviewSettings& settings);

// One axis of the CoM, driven from its own model, or from the observer's estimate of the robot's
// state when set_state() is called each cycle (zmp_observer.h). Not thread-safe.
class PreviewController {
 public:
  PreviewController(const PreviewSettings& settings, const PreviewGains& gains);

  // How many future references step() needs: N.
  std::size_t preview_length() const { return gains_.preview.size(); }
  // One cycle: `zmp_ref_m` holds p_ref(k), p_ref(k+1), ..., p_ref(k+N) (N + 1 values; throws
  // std::invalid_argument otherwise). Returns the jerk u(k) and moves the state to x(k+1).
  double step(const std::vector<double>& zmp_ref_m);

  const Eigen::Vector3d& state() const { return x_; }       // [c, c', c''] of the axis
  double zmp_m() const { return (model_.C * x_).value(); }  // p(k) of the model
  // Starts again from `state`, at rest error-wise (the integral cleared).
  void reset(const Eigen::Vector3d& state);
  // Takes `state` as x(k) for the next step (the observer's estimate), the integral kept.
  void set_state(const Eigen::Vector3d& state) { x_ = state; }

 private:
  CartTable model_;
  PreviewGains gains_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  double error_sum_m_ = 0.0;
};

}  // namespace naoloop::preview_walk
