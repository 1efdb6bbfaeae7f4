// One step of the open-loop gait: where each foot starts and ends, and where it is at a phase.
// The equations are written in walk_engine.h; this file implements them as pure functions.
#pragma once

#include "motion/stability/balance_controller.h"
#include "motion/walk/walk_parameters.h"

namespace naoloop::walk {

// A sole's offset from its stand place, in the level hip frame (see walk_engine.h): metres, rad.
struct FootPlace {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct FeetPlaces {
  FootPlace left, right;
};

struct Speeds {
  double forward_mps = 0.0;
  double left_mps = 0.0;
  double turn_rad_s = 0.0;
};

struct StepPlan {
  stability::SupportFoot support = stability::SupportFoot::kRight;  // kLeft or kRight: foot on the floor
  FeetPlaces start, end;
};

struct FeetAtPhase {
  FeetPlaces places;
  double left_lift_m = 0.0, right_lift_m = 0.0;
  double sway_left_m = 0.0;  // torso moved towards +y by this much (towards the support foot)
};

// The speeds clamped to the engine's limits.
Speeds clamp_speeds(const Speeds& requested, const WalkParameters& p);
// One step of acceleration: each speed moves towards `target` by at most accel * period_s.
Speeds accelerate(const Speeds& current, const Speeds& target, const WalkParameters& p);
// The step that starts from `start` on `support` at `speeds`.
StepPlan plan_step(const FeetPlaces& start, stability::SupportFoot support, const Speeds& speeds,
                   const WalkParameters& p);
// The feet at `phase` (clamped to [0, 1]) of a step.
FeetAtPhase feet_at_phase(const StepPlan& plan, double phase, const WalkParameters& p);

// The smooth 0 -> 1 profile of the swing: (1 - cos(pi s)) / 2, s clamped to [0, 1].
double smooth_step(double s);

}  // namespace naoloop::walk
