// A scripted walk: the true poses of a robot walking from waypoint to waypoint, with kidnaps (the
// robot carried elsewhere without its odometry knowing). Field frame: field/README.md.
//
// Each step of dt_s the robot walks omnidirectionally towards its current waypoint at up to
// speed_mps, turning at up to turn_rad_s towards the direction of travel while the waypoint is
// farther than face_travel_m, else towards the waypoint's heading; a waypoint within 5 cm and
// 0.05 rad is reached and the next one becomes current (after the last, the first again).
#pragma once

#include <string>
#include <vector>

#include "localization/field/field_pose.h"

namespace naoloop::percept_sim {

struct Kidnap {
  double t_s = 0.0;
  field::FieldPose to;
};

struct WalkScript {
  std::string name;
  field::FieldPose start;
  std::vector<field::FieldPose> waypoints;  // at least one
  std::vector<Kidnap> kidnaps;              // in time order
  double duration_s = 60.0;
  double dt_s = 0.1;
  double speed_mps = 0.2;
  double turn_rad_s = 0.8;
  double face_travel_m = 0.5;
};

struct TruthSample {
  double t_s = 0.0;
  field::FieldPose pose;
  bool kidnapped = false;  // the robot was carried here since the previous sample
};

// The true poses at t = 0, dt, 2 dt, ... up to duration_s. Throws std::invalid_argument for a script
// without waypoints, a step outside (0, 1] s, a duration outside (0, 3600] s or non-positive speeds.
std::vector<TruthSample> simulate_walk(const WalkScript& script);

}  // namespace naoloop::percept_sim
