// The running walk's footsteps: the plan from the current support foot to preview_s ahead, re-made
// from the newest walk command at every support change, and the feet it puts where at a time.
//
// Frame: the walk's ground frame of zmp_reference.h (the odometry frame of walking_engine.h). Times
// are the engine's clock (s). Support i holds from supports[i].start_s to supports[i+1].start_s; its
// swing foot lifts at supports[i].start_s and lands at supports[i+1].start_s - double_support_s
// (swing_trajectory.h), then the ZMP crosses to it. The steps come from FootstepPlanner::limited_step
// (the ellipsoid, the forward change limit, the leading foot), the first support from its rule (the
// right foot supports first unless the walk leads to the right).
//
// The support under way and the next landing are kept when the plan is re-made: the foot in the air
// never changes its target, except by the step adjustment (adjust_next_landing). A stop plans steps
// of the zero command until one has no stance change at all; that step is not taken: the foot in
// the air comes down beside the support foot instead, at the support's planned end, and the ZMP
// returns to the middle of the feet within one double support.
#pragma once

#include <deque>

#include "motion/preview_walk/footstep_planner.h"
#include "motion/preview_walk/preview_walk_parameters.h"
#include "motion/preview_walk/swing_trajectory.h"
#include "motion/preview_walk/zmp_reference.h"

namespace naoloop::preview_walk {

struct PlannedSupport {
  bool left = false;     // the supporting foot
  FootPose foot;         // its sole's ground pose (z = 0)
  StancePose stance;     // the stance after the step that put it down
  StancePose change;     // that step's stance change (the planner's `previous`)
  double start_s = 0.0;  // its single support begins: the other foot lifts
};

enum class Contact { kBoth, kLeft, kRight };  // which feet carry the robot

struct FeetNow {
  FootPose left, right;  // the soles' ground poses; z is the lift
  Contact contact = Contact::kBoth;
  double phase = 0.0;  // of the support under way, (t - start_s) / step_s; 0 before the first
};

class StepQueue {
 public:
  StepQueue(const PreviewWalkParameters& parameters, double hip_half_width_m);

  // A walk from the stand with the feet beside each other at `stance`; the first lift at first_lift_s.
  void start(const StancePose& stance, const WalkCommand& command, double first_lift_s, double now_s);
  // To `now_s`: takes the supports whose time has come, re-makes the plan after the next landing at
  // a new support (and resumes a stop not yet under way when `stop` is false), plans ahead to
  // now_s + preview_s. True when a new support began.
  bool advance(double now_s, const WalkCommand& command, bool stop);
  // Moves the next landing (the foot in the air) by `shift` (ground frame, m) and re-makes the plan
  // after it with `command`.
  void adjust_next_landing(const Eigen::Vector2d& shift_m, const WalkCommand& command, double now_s);

  // A shift of the next landing that the plan does not see (a balance controller's step adjustment,
  // ground frame, m): the swing foot goes there, and it stays there once down.
  void set_landing_shift(const Eigen::Vector2d& shift_m) { landing_shift_m_ = shift_m; }

  bool stopping() const { return stopped_; }
  // The stop planned and its ZMP back in the middle for stop_settle_s.
  bool finished(double now_s) const;
  FeetNow feet_at(double now_s) const;
  FootstepPlan zmp_plan() const;
  const std::deque<PlannedSupport>& supports() const { return supports_; }
  // Where the foot in the air lands and when (the stop's final place after the last support).
  const FootPose& next_landing() const;
  double next_touchdown_s() const;
  // The ZMP target of a sole (its origin moved by zmp_forward_m and zmp_inward_m), ground frame.
  Eigen::Vector2d zmp_target(const FootPose& foot, bool left) const;
  // The ZMP in the middle of a stance's feet.
  Eigen::Vector2d stance_zmp(const StancePose& stance) const;
  FootPose foot_of(const StancePose& stance, bool left) const;
  const FootstepPlanner& planner() const { return planner_; }

 private:
  void extend(const WalkCommand& command, bool stop, double horizon_s);

  PreviewWalkParameters parameters_;
  FootstepPlanner planner_;
  std::deque<PlannedSupport> supports_;
  FootPose swing_from_;  // where the foot in the air lifted off
  StancePose start_stance_;
  bool stopped_ = false;  // the last support is planned
  double end_s_ = 0.0;    // the last swing lands; the ZMP crosses to the middle
  FootPose final_foot_;   // where the last swing lands
  Eigen::Vector2d landing_shift_m_ = Eigen::Vector2d::Zero();
};

}  // namespace naoloop::preview_walk
