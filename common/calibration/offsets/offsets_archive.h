// The station's archive of every robot's offsets, one YAML file per version:
//   <dir>/<robot_id>/v000001.yaml, v000002.yaml, ...
// Versions only grow. Files are written atomically, so a crash never leaves a broken version.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calibration/offsets/robot_offsets.h"

namespace naoloop::offsets {

class OffsetsArchive {
 public:
  explicit OffsetsArchive(std::string dir);

  const std::string& dir() const { return dir_; }

  std::vector<std::string> robots() const;
  // Every stored version of `robot_id`, oldest first. Unreadable files, and files whose robot id
  // or version differ from their place (<robot_id>/v<version>.yaml), are skipped with a warning
  // on stderr (nothing is deleted).
  std::vector<RobotOffsets> history(const std::string& robot_id) const;
  std::optional<RobotOffsets> latest(const std::string& robot_id) const;

  // Stores `offsets` as the robot's next version (latest + 1) and returns what was stored.
  RobotOffsets store_next(RobotOffsets offsets);

  // Stores `offsets` under its own version if that is newer than the latest; false otherwise.
  bool adopt(const RobotOffsets& offsets);

  // Stores the version before the latest again, as a new version; throws std::invalid_argument if
  // the robot has fewer than two versions.
  RobotOffsets revert(const std::string& robot_id);

 private:
  std::string path_of(const std::string& robot_id, std::uint32_t version) const;
  std::uint32_t highest_version_on_disk(const std::string& robot_id) const;
  std::string dir_;
};

// The station's default archive directory: $NAOLOOP_STATION_DIR, else $HOME/.naoloop/station.
std::string default_station_dir();

// The station's default identity: $NAOLOOP_STATION_ID, else the host name, so two stations on one
// network differ unless told otherwise. A station's solver solves only the sessions its front end
// commanded under the same identity.
std::string default_station_id();

}  // namespace naoloop::offsets
