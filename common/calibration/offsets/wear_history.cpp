#include "calibration/offsets/wear_history.h"

namespace naoloop::offsets {

WearHistory wear_history(const std::string& robot_id, const std::vector<RobotOffsets>& versions) {
  constexpr const char* kPrefix = "Backlash/";
  WearHistory out;
  out.robot_id = robot_id;
  out.versions = static_cast<int>(versions.size());
  for (const RobotOffsets& v : versions) {
    for (const NamedEstimate& p : v.parameters) {
      if (p.name.rfind(kPrefix, 0) != 0) continue;
      out.joints[p.name.substr(9)].push_back(
          {v.version, v.stamp_ns, v.session_id, p.value_rad, p.stddev_rad});
    }
  }
  return out;
}

}  // namespace naoloop::offsets
