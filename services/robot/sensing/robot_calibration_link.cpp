#include "robot/sensing/robot_calibration_link.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "calibration/wire/calibration_codec.h"
#include "robot/sensing/wall_clock.h"

namespace naoloop::sensing {
namespace {

// A write of the offsets file that was cut short (the service killed mid-write) leaves its
// temporary file (".offsets.yaml.XXXXXX", see offsets::write_atomically) beside the intact old
// file. Only this service writes there, so on start every such leftover is removed.
void remove_unfinished_writes(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.parent_path();
  std::error_code error;
  if (!fs::is_directory(dir, error)) return;
  const std::string prefix = "." + target.filename().string() + ".";
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_regular_file(error)) continue;
    if (fs::remove(entry.path(), error)) {
      std::cerr << "naoloop-sensing: removed " << entry.path().string() << ", left by an unfinished write\n";
    }
  }
}

std::optional<offsets::RobotOffsets> load_stored(const std::string& path, const std::string& robot_id,
                                                 const RobotCalibrationLinkOptions& options) {
  if (options.remove_unfinished_writes) remove_unfinished_writes(path);
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    auto stored = offsets::load_offsets(path);
    if (stored.robot_id != robot_id)
      throw std::invalid_argument("it belongs to robot '" + stored.robot_id + "'");
    std::cerr << "naoloop-sensing: applying stored offsets version " << stored.version << " from " << path
              << "\n";
    return stored;
  } catch (const std::exception& e) {
    // Left in place untouched; a newer valid version from the station replaces it.
    std::cerr << "naoloop-sensing: ignoring stored offsets " << path << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace

std::string robot_offsets_path(const std::string& config_dir, const std::string& robot_id) {
  std::string dir = config_dir;
  if (dir.empty()) {
    const char* home = std::getenv("HOME");
    dir = std::string(home != nullptr ? home : ".") + "/.naoloop/robot/" + robot_id;
  }
  return dir + "/offsets.yaml";
}

RobotCalibrationLink::RobotCalibrationLink(dds::Participant& participant, const std::string& robot_id,
                                           std::string offsets_path, RobotCalibrationLinkOptions options)
    : robot_id_(robot_id),
      offsets_path_(std::move(offsets_path)),
      options_(options),
      offsets_(load_stored(offsets_path_, robot_id_, options_)),
      status_writer_(participant, dds::topics::kCalibrationStatus),
      offsets_reader_(participant, dds::topics::kCalibrationOffsets,
                      [this](const msg::CalibrationOffsets& m, const auto&) { on_offsets(m); }) {}

void RobotCalibrationLink::answer_command(const std::string& session_id, std::uint32_t command_id) {
  std::lock_guard<std::mutex> lock(command_mutex_);
  session_id_ = session_id;
  command_id_ = command_id;
}

RobotCalibrationLink::AnsweredCommand RobotCalibrationLink::answered_command() {
  std::lock_guard<std::mutex> lock(command_mutex_);
  return {session_id_, command_id_};
}

void RobotCalibrationLink::publish_status(msg::CalibrationState state, const std::string& message) {
  publish_status(state, message, answered_command());
}

void RobotCalibrationLink::publish_status(msg::CalibrationState state, const std::string& message,
                                          const AnsweredCommand& answered) {
  msg::CalibrationStatus status;
  status.robot_id(robot_id_);
  status.source("robot");
  status.state(state);
  status.message(message);
  status.stamp_ns(wall_clock_ns());
  status.session_id(answered.session_id);
  status.command_id(answered.command_id);
  status_writer_.write(status);
}

std::optional<offsets::RobotOffsets> RobotCalibrationLink::applied() const {
  std::lock_guard<std::mutex> lock(offsets_mutex_);
  return offsets_;
}

void RobotCalibrationLink::on_offsets(const msg::CalibrationOffsets& message) {
  if (message.robot_id() != robot_id_) return;
  if (message.version() == 0) {  // 0 means "never calibrated": no offsets to apply
    if (options_.report_unversioned_offsets) {
      std::cerr << "naoloop-sensing: rejecting offsets without a version from station '"
                << message.station_id() << "'\n";
    }
    return;
  }
  offsets::RobotOffsets received;
  try {
    received = wire::from_message(message);
  } catch (const std::exception& e) {
    std::cerr << "naoloop-sensing: rejecting offsets version " << message.version() << ": " << e.what()
              << "\n";
    return;
  }
  std::lock_guard<std::mutex> lock(offsets_mutex_);
  if (offsets_ && offsets_->version >= received.version) return;
  try {
    offsets::save_offsets(offsets_path_, received);  // stored before it is applied
  } catch (const std::exception& e) {
    std::cerr << "naoloop-sensing: cannot store offsets version " << received.version << ": " << e.what()
              << "\n";
    return;
  }
  std::cerr << "naoloop-sensing: applying offsets version " << received.version << " from station '"
            << received.station_id << "'\n";
  offsets_ = std::move(received);
}

}  // namespace naoloop::sensing
