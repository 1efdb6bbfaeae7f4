// The preview walk's state observer in the loop: one ZmpObserver (zmp_observer.h) per horizontal axis
// of the walk's ground frame, fed the kinematic CoM and the FSR centre of pressure each cycle. The
// readings describe the robot delay_cycles ago; the observer moves its estimate of then forward with
// the jerks the controllers applied since (the delay compensated). Without a pressure reading (the
// robot lifted, the FSRs unloaded) only the model's step is taken.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "motion/preview_walk/preview_walk_parameters.h"
#include "motion/preview_walk/zmp_observer.h"

namespace naoloop::preview_walk {

class WalkObserver {
 public:
  // Throws std::invalid_argument for settings zmp_observer.h refuses.
  WalkObserver(const ObserverParameters& parameters, double cycle_s, double com_height_m);

  // Every remembered cycle at these states ([c, c', c''] per axis).
  void reset(const Eigen::Vector3d& x, const Eigen::Vector3d& y);
  // The jerks applied this cycle.
  void predict(const Eigen::Vector2d& jerk_m_s3);
  // The readings that arrived now (ground frame, m).
  void correct(const Eigen::Vector2d& kinematic_com_m, const std::optional<Eigen::Vector2d>& zmp_m);

  const Eigen::Vector3d& x() const { return x_.state(); }
  const Eigen::Vector3d& y() const { return y_.state(); }
  Eigen::Vector2d com_m() const { return {x()(0), y()(0)}; }
  Eigen::Vector2d velocity_mps() const { return {x()(1), y()(1)}; }
  Eigen::Vector2d zmp_m() const { return {x_.zmp_m(), y_.zmp_m()}; }

 private:
  static ObserverSettings settings(const ObserverParameters& p, double cycle_s, double com_height_m);

  ZmpObserver x_, y_;
};

}  // namespace naoloop::preview_walk
