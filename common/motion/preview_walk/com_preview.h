// The CoM of a footstep plan: one PreviewController per horizontal axis (x forward, y left, the
// walk's ground frame of zmp_reference.h), each fed the plan's ZMP reference preview_s ahead.
#pragma once

#include <Eigen/Core>

#include "motion/preview_walk/preview_controller.h"
#include "motion/preview_walk/zmp_reference.h"

namespace naoloop::preview_walk {

class ComPreview {
 public:
  // Starts at time 0 with the CoM at rest above `initial_com_m` (on the floor plane: x, y).
  ComPreview(const PreviewSettings& settings, ZmpReference reference, const Eigen::Vector2d& initial_com_m);

  // Moves both axes one cycle on.
  void step();

  double time_s() const { return static_cast<double>(cycle_) * cycle_s_; }
  Eigen::Vector2d com_m() const;
  Eigen::Vector2d com_velocity_mps() const;
  Eigen::Vector2d zmp_m() const;  // of the model, at time_s()
  const ZmpReference& reference() const { return reference_; }

 private:
  double cycle_s_;
  ZmpReference reference_;
  PreviewController x_;
  PreviewController y_;
  long long cycle_ = 0;
};

}  // namespace naoloop::preview_walk
