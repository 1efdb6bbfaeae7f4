// A robot's joint wear over time, from the station's archive: each stored version of its offsets
// that holds measured backlash (named estimates "Backlash/<joint>", a --measure-backlash session)
// gives one point per joint.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "calibration/offsets/robot_offsets.h"

namespace naoloop::offsets {

struct WearPoint {
  std::uint32_t version = 0;
  std::uint64_t stamp_ns = 0;
  std::string session_id;
  double play_rad = 0.0;  // backlash half-width
  double stddev_rad = 0.0;
};

struct WearHistory {
  std::string robot_id;
  int versions = 0;  // versions in the archive (with or without backlash)
  std::map<std::string, std::vector<WearPoint>>
      joints;  // by joint name ("LKneePitch", "HipYawPitch"), oldest first
};

// From the archive's versions of one robot, oldest first.
WearHistory wear_history(const std::string& robot_id, const std::vector<RobotOffsets>& versions);

}  // namespace naoloop::offsets
