#include "motion/walk/kick_motion.h"

namespace naoloop::walk {

KickPose kick_pose(const KickParameters& k, double t, bool kick_left) {
  const double side = kick_left ? 1.0 : -1.0;
  const double t1 = k.shift_s, t2 = t1 + k.lift_s, t3 = t2 + k.swing_s, t4 = t3 + k.return_s,
               t5 = t4 + k.lower_s, t6 = t5 + k.unshift_s;
  KickPose out;
  double shift = 1.0;
  if (t < t1) {
    shift = smooth_step(t / k.shift_s);
  } else if (t < t2) {
    const double s = smooth_step((t - t1) / k.lift_s);
    out.kicking_lift_m = k.lift_height_m * s;
    out.kicking.x_m = -k.back_m * s;
  } else if (t < t3) {
    out.kicking_lift_m = k.lift_height_m;
    out.kicking.x_m = -k.back_m + (k.forward_m + k.back_m) * smooth_step((t - t2) / k.swing_s);
  } else if (t < t4) {
    out.kicking_lift_m = k.lift_height_m;
    out.kicking.x_m = k.forward_m * (1.0 - smooth_step((t - t3) / k.return_s));
  } else if (t < t5) {
    out.kicking_lift_m = k.lift_height_m * (1.0 - smooth_step((t - t4) / k.lower_s));
  } else {
    shift = 1.0 - smooth_step((t - t5) / k.unshift_s);
  }
  if (t >= t6) shift = 0.0;
  out.torso_left_m = -side * k.shift_m * shift;
  // While lifted the kicking foot follows half the torso shift (keeps its leg's hip and ankle roll
  // within their limits).
  if (k.lift_height_m > 0) out.kicking.y_m = 0.5 * out.torso_left_m * out.kicking_lift_m / k.lift_height_m;
  return out;
}

}  // namespace naoloop::walk
