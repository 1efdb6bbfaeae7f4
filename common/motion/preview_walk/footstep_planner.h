// Footsteps from a walk command: each step moves the stance (the point midway between the feet,
// with the walk's heading) by the command over one step, limited to an ellipsoid of step sizes and
// by how much a step may grow or shrink from the one before; a stop sets the feet side by side.
//
// Frames: the walk's ground frame (x forward, y left at the start, z up, origin on the floor where
// the walk started; yaw counter-clockwise about z). A stance pose (x, y, yaw) is the midpoint of the
// feet and the walk's heading; the left foot is at +stance_width_m / 2 along the stance's y, the
// right foot at -stance_width_m / 2.
//
// Sideways and turning steps are carried by the leading foot (the left one for a step or turn to
// the left): its step moves the stance twice the command's share, the other foot's step does not,
// so the feet never cross.
#pragma once

#include <Eigen/Core>

#include "motion/preview_walk/zmp_reference.h"

namespace naoloop::preview_walk {

struct StancePose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct WalkCommand {
  double forward_mps = 0.0;  // along the stance's x
  double left_mps = 0.0;     // along the stance's y
  double turn_rad_s = 0.0;   // counter-clockwise
};

// The largest single step (the stance's change in one step); a step of (dx, dy, dyaw) is taken when
// (dx / max)^2 + (dy / max_left_m)^2 + (dyaw / max_turn_rad)^2 <= 1 (max: forward or backward),
// otherwise it is scaled down onto that ellipsoid, keeping its direction. Only the forward share
// is limited in its change from step to step (the walk's acceleration); the sideways and turning
// shares alternate with the leading foot and are limited by the ellipsoid alone.
struct StepLimits {
  double max_forward_m = 0.08;
  double max_backward_m = 0.05;
  double max_left_m = 0.05;  // a step of the leading foot moves the stance at most this far
  double max_turn_rad = 0.5;
  double max_change_m = 0.02;  // a forward (or backward) step's change from the one before
};

struct GaitTiming {
  double step_s = 0.4;             // one support, single and double
  double double_support_s = 0.08;  // the end of each support
  double stance_width_m = 0.10;    // between the feet' centres (the robot's hip width and foot spread)
};

class FootstepPlanner {
 public:
  // Throws std::invalid_argument naming a limit or timing that is not a positive finite number, or
  // a double support not shorter than the step.
  FootstepPlanner(StepLimits limits, GaitTiming timing);

  // The plan of `steps` steps of `command` from a stand at `start` (both feet down), the first
  // support starting at start_s, the right foot supporting first unless the first step leads to the
  // right; then a stop: the last swing foot comes down beside the support foot. Throws
  // std::invalid_argument for a command that is not finite or for steps < 1.
  FootstepPlan plan(const StancePose& start, const WalkCommand& command, int steps, double start_s) const;

  // The stance change of the next step from `previous` (the change of the step before), limited.
  StancePose limited_step(const WalkCommand& command, const StancePose& previous, bool left_swings) const;

  // Where a foot of a stance stands: +-stance_width_m / 2 along the stance's y.
  Eigen::Vector2d foot_of(const StancePose& stance, bool left) const;
  // The stance moved by a step's change, given in the stance's own frame.
  static StancePose moved(const StancePose& stance, const StancePose& change);
  const GaitTiming& timing() const { return timing_; }

 private:
  StepLimits limits_;
  GaitTiming timing_;
};

}  // namespace naoloop::preview_walk
