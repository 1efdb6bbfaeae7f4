// The ZMP reference of a footstep plan, in the walk's ground frame (x forward, y left, origin on the
// floor where the walk started; the reference is a point on the floor, m).
//
// Support i is the foot on the ground from supports[i].start_s until supports[i+1].start_s. The
// ZMP rests on that foot, then crosses to the next one along a straight line during the last
// double_support_s of the support (both feet on the ground). A support with a roll r moves its ZMP
// from foot - r / 2 to foot + r / 2 at constant speed over its single support (heel to toe), and the
// crossings run between those ends. Before the first support the ZMP is
// at `start_m` (between the feet) and crosses to the first foot during the double support before
// supports[0].start_s; after the last support's start it stays on that foot until `end_s`, then
// crosses back to `end_m` (between the feet again) within one double support.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace naoloop::preview_walk {

struct Support {
  Eigen::Vector2d foot_m;  // the supporting foot's ZMP target (its sole's centre), ground frame
  double start_s = 0.0;    // single support on this foot begins (the previous foot lifts)
  Eigen::Vector2d roll_m = Eigen::Vector2d::Zero();  // the ZMP's travel along the foot (heel to toe)
};

struct FootstepPlan {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();  // the ZMP before the walk
  std::vector<Support> supports;                      // in time order
  double end_s = 0.0;                                 // the walk's last support ends
  Eigen::Vector2d end_m = Eigen::Vector2d::Zero();    // the ZMP after the walk
  double double_support_s = 0.08;
};

class ZmpReference {
 public:
  // Throws std::invalid_argument naming what is wrong: a time or position that is not finite,
  // supports out of time order or closer than one double support, an end before the last support.
  explicit ZmpReference(FootstepPlan plan);

  Eigen::Vector2d at(double t_s) const;
  // The support foot at t_s (its index in the plan), or -1 before the first and after end_s.
  int support_at(double t_s) const;
  // True if both feet are on the ground at t_s (also before the first support and after the end).
  bool double_support_at(double t_s) const;

 private:
  Eigen::Vector2d crossing(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double t_s,
                           double arrive_s) const;
  FootstepPlan plan_;
};

}  // namespace naoloop::preview_walk
