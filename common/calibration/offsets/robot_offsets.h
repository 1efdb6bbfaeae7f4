// A robot's calibration offsets as stored on the robot and in the station's archive.
//
// Convention (the report's eq. 1.1): true angle = measured angle + offset, for joints and for the
// inertial torso angles. Camera corrections are extra rotations of each camera frame (roll about x,
// pitch about y, yaw about z, applied in that order after the nominal camera mounting).
// Files are YAML with degrees in keys that say so; in memory everything is radians.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "platform/robot/nao_joints.h"

namespace naoloop::offsets {

struct NamedEstimate {
  std::string name;  // a calibration parameter: "LHipRoll", "HipYawPitch", "TopCameraY", "ImuRoll", ...
  double value_rad = 0.0;
  double stddev_rad = 0.0;
};

struct RobotOffsets {
  std::string robot_id;
  std::uint32_t version = 0;  // 0: never calibrated
  std::string session_id;
  std::string station_id;
  std::uint64_t stamp_ns = 0;
  std::array<double, robot::kNumJoints> joint_offset_rad{};
  std::array<double, robot::kNumJoints> joint_stddev_rad{};
  std::array<double, 3> camera_top_rpy_rad{};
  std::array<double, 3> camera_bottom_rpy_rad{};
  std::array<double, 3> camera_top_stddev_rad{};
  std::array<double, 3> camera_bottom_stddev_rad{};
  std::array<double, 2> inertial_offset_rad{};  // torso roll, pitch
  std::array<double, 2> inertial_stddev_rad{};
  std::vector<NamedEstimate> parameters;
  double rms_reprojection_px = 0.0;
  double max_reprojection_px = 0.0;
  std::uint32_t samples = 0;
  bool accepted = false;
  std::string verdict;
};

// Throws std::invalid_argument naming the first problem: empty or unsafe robot id (it becomes a
// file name), a non-finite value, an offset beyond 30 deg, a negative standard deviation, a named
// parameter that is unknown, named twice or disagrees with the offset applied for it (joints and
// cameras as they are, ImuRoll/ImuPitch as the negated inertial offsets).
void validate(const RobotOffsets& offsets);

std::string to_yaml(const RobotOffsets& offsets);
// Parses and validates; throws util::InputError naming the source and the key that is missing,
// unknown or wrong (with its line). Every value a robot applies must be present with its standard
// deviation: all 25 joints, roll/pitch/yaw of both cameras, inertial roll/pitch (a file cut short is
// refused, never read as zero offsets).
RobotOffsets from_yaml(const std::string& text, const std::string& source = "offsets");

// Writes atomically: a temporary file in the same directory, flushed to disk, then renamed over
// `path`, then the directory flushed. A crash leaves the old file or the new one, never a mix.
void write_atomically(const std::string& path, const std::string& content);

// Reads and validates `path`; throws util::InputError if it is malformed.
RobotOffsets load_offsets(const std::string& path);
void save_offsets(const std::string& path, const RobotOffsets& offsets);

}  // namespace naoloop::offsets
