// How much of a walking engine's planned steps the feet make over the floor. A NAO's feet slip back
// a little at every step on carpet (the physics NAO's preview walk makes about two thirds of its
// planned step length), so the odometry the localization is moved by is the engine's steps scaled by
// these shares, measured per engine and floor (walk configuration key `odometry_scale`; each
// engine's file says how its figures were measured). Turns are the gyro's (gyro_odometry.h).
#pragma once

namespace naoloop::config {
class Fields;
}

namespace naoloop::walk {

struct OdometryScale {
  double forward = 1.0;  // ground distance per planned metre along the torso's x
  double left = 1.0;     // the same along y
};

// Reads `odometry_scale: {forward: F, left: L}` (both optional, each in (0, 2]) from a walk
// configuration's root into `scale`. Throws util::InputError naming the key for a value out of range
// or an unknown key.
void read_odometry_scale(const config::Fields& root, OdometryScale& scale);

}  // namespace naoloop::walk
