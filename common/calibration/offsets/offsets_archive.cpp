#include "calibration/offsets/offsets_archive.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string_view>

#include "platform/util/integer_text.h"

namespace naoloop::offsets {

namespace fs = std::filesystem;

OffsetsArchive::OffsetsArchive(std::string dir) : dir_(std::move(dir)) { fs::create_directories(dir_); }

std::string OffsetsArchive::path_of(const std::string& robot_id, std::uint32_t version) const {
  char name[32];
  std::snprintf(name, sizeof(name), "v%06u.yaml", version);
  return (fs::path(dir_) / robot_id / name).string();
}

std::uint32_t OffsetsArchive::highest_version_on_disk(const std::string& robot_id) const {
  std::uint32_t highest = 0;
  const fs::path robot_dir = fs::path(dir_) / robot_id;
  if (!fs::is_directory(robot_dir)) return 0;
  for (const auto& entry : fs::directory_iterator(robot_dir)) {
    // "v" six digits ".yaml", as path_of() names it: no sign, no space (sscanf("%6u") read "v-00001"
    // as 4294967295).
    const std::string name = entry.path().filename().string();
    if (name.size() != 12 || name[0] != 'v' || name.compare(7, 5, ".yaml") != 0) continue;
    if (const auto version = util::integer_from_text<std::uint32_t>(std::string_view(name).substr(1, 6))) {
      highest = std::max(highest, *version);
    }
  }
  return highest;
}

std::vector<std::string> OffsetsArchive::robots() const {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    if (entry.is_directory()) out.push_back(entry.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<RobotOffsets> OffsetsArchive::history(const std::string& robot_id) const {
  std::vector<RobotOffsets> out;
  const fs::path robot_dir = fs::path(dir_) / robot_id;
  if (!fs::is_directory(robot_dir)) return out;
  for (const auto& entry : fs::directory_iterator(robot_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != 12 || name[0] != 'v' || entry.path().extension() != ".yaml") continue;
    try {
      RobotOffsets stored = load_offsets(entry.path().string());
      // A file is the version its name says, of the robot its folder names; any other is not
      // this archive's and is never published from it.
      if (stored.robot_id != robot_id || entry.path().string() != path_of(robot_id, stored.version)) {
        throw std::invalid_argument("it holds version " + std::to_string(stored.version) + " of robot '" +
                                    stored.robot_id + "'");
      }
      out.push_back(std::move(stored));
    } catch (const std::exception& e) {
      std::cerr << "offsets archive: skipping " << entry.path() << ": " << e.what() << "\n";
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.version < b.version; });
  return out;
}

std::optional<RobotOffsets> OffsetsArchive::latest(const std::string& robot_id) const {
  auto all = history(robot_id);
  if (all.empty()) return std::nullopt;
  return all.back();
}

RobotOffsets OffsetsArchive::store_next(RobotOffsets offsets) {
  validate(offsets);
  // Numbered after every file present, readable or not, so nothing stored is overwritten.
  offsets.version = highest_version_on_disk(offsets.robot_id) + 1;
  save_offsets(path_of(offsets.robot_id, offsets.version), offsets);
  return offsets;
}

bool OffsetsArchive::adopt(const RobotOffsets& offsets) {
  validate(offsets);
  if (offsets.version <= highest_version_on_disk(offsets.robot_id)) return false;
  save_offsets(path_of(offsets.robot_id, offsets.version), offsets);
  return true;
}

RobotOffsets OffsetsArchive::revert(const std::string& robot_id) {
  auto all = history(robot_id);
  if (all.size() < 2) {
    throw std::invalid_argument("robot '" + robot_id + "' has " + std::to_string(all.size()) +
                                " stored version(s); reverting needs at least two");
  }
  RobotOffsets previous = all[all.size() - 2];
  previous.verdict = "reverted to version " + std::to_string(previous.version);
  return store_next(previous);
}

std::string default_station_id() {
  if (const char* id = std::getenv("NAOLOOP_STATION_ID"); id != nullptr && *id != '\0') return id;
  char host[256] = {};
  if (::gethostname(host, sizeof(host) - 1) == 0 && host[0] != '\0') return host;
  return "station";
}

std::string default_station_dir() {
  if (const char* dir = std::getenv("NAOLOOP_STATION_DIR"); dir != nullptr && *dir != '\0') return dir;
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr ? home : ".") + "/.naoloop/station";
}

}  // namespace naoloop::offsets
