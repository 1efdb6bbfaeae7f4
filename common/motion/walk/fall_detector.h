// Whether the robot lies, from its inertial board alone (what a NAO knows of itself): the torso's
// tilt from the vertical, from the board's roll and pitch (Z-Y-X Euler angles against gravity):
// cos(tilt) = cos(roll) cos(pitch).
//
//   upright --(tilt > fallen_tilt_rad for fallen_after_s)--> fallen
//   fallen  --(tilt < upright_tilt_rad for upright_after_s)--> upright (got up, or set down standing)
//
// The hysteresis keeps a stumble (a few tenths of a second past the threshold) from counting and a
// robot rocking on the floor from counting as up. A NAO's walk leans a few degrees; 45 deg is where
// the ground truth of the physics NAO says fallen too (physics/nao_body.h).
#pragma once

namespace naoloop::walk {

struct FallDetectorParameters {
  double fallen_tilt_rad = 0.785;  // 45 deg
  double fallen_after_s = 0.3;
  double upright_tilt_rad = 0.26;  // 15 deg
  double upright_after_s = 1.0;
};

class FallDetector {
 public:
  // Throws std::invalid_argument unless 0 < upright_tilt_rad < fallen_tilt_rad < pi/2 and both
  // times are >= 0.
  explicit FallDetector(const FallDetectorParameters& parameters = {});

  // One cycle of `dt_s` with the board's angles; returns whether the robot lies now. Non-finite
  // angles or dt leave the state as it was.
  bool update(double roll_rad, double pitch_rad, double dt_s);
  bool fallen() const { return fallen_; }
  int falls() const { return falls_; }  // upright -> fallen so far

 private:
  FallDetectorParameters parameters_;
  bool fallen_ = false;
  double beyond_s_ = 0.0;  // how long the tilt has said the other state
  int falls_ = 0;
};

}  // namespace naoloop::walk
