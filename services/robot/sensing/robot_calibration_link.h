// The robot's side of calibration, one for every backend that executes calibration poses (sim,
// lola): the statuses it sends and the offsets it keeps.
//
// WRITES  naoloop/calibration_status   (CalibrationStatus, source "robot"; the session and command id
//                                      of the newest calibration command answered)
// READS   naoloop/calibration_offsets  (durable; this robot's key only). A newer version than the one
//                                      applied is stored atomically in the offsets file, then applied;
//                                      version 0 ("never calibrated") and messages that do not decode
//                                      (non-finite values, ...) are dropped.
// At construction, before the reader exists: the stored offsets file is loaded if it is this robot's
// (a file of another robot or one that does not parse is left untouched and ignored; a newer valid
// version from the station replaces it).
// PARAMETERS
//   robot_id      the key of every status and of the offsets this robot takes
//   offsets_path  the offsets file (robot_offsets_path)
//   options       what the backends do differently (RobotCalibrationLinkOptions)
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "calibration/offsets/robot_offsets.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"

namespace naoloop::sensing {

// Where a robot keeps its offsets: <config_dir>/offsets.yaml, config_dir empty meaning
// $HOME/.naoloop/robot/<robot_id>.
std::string robot_offsets_path(const std::string& config_dir, const std::string& robot_id);

struct RobotCalibrationLinkOptions {
  // An offsets message of version 0 is said on stderr ("rejecting offsets without a version"), else
  // dropped silently.
  bool report_unversioned_offsets = false;
  // Before loading: the temporary files a cut-short write of the offsets file left beside it
  // (".offsets.yaml.XXXXXX", offsets::write_atomically) are removed, each said on stderr.
  bool remove_unfinished_writes = false;
};

class RobotCalibrationLink {
 public:
  RobotCalibrationLink(dds::Participant& participant, const std::string& robot_id, std::string offsets_path,
                       RobotCalibrationLinkOptions options);

  // The command a status answers: the session and the command's id.
  struct AnsweredCommand {
    std::string session_id;
    std::uint32_t command_id = 0;
  };

  // The calibration command the following statuses answer.
  void answer_command(const std::string& session_id, std::uint32_t command_id);
  AnsweredCommand answered_command();
  // A status answering the command answered now, or `answered` (a loop that saw the robot settle
  // takes the command under the robot's lock: a command arriving before the status is written must
  // not be reported settled).
  void publish_status(msg::CalibrationState state, const std::string& message);
  void publish_status(msg::CalibrationState state, const std::string& message,
                      const AnsweredCommand& answered);

  // The offsets applied to every reading now (calibrated = raw + offset); none before the first.
  std::optional<offsets::RobotOffsets> applied() const;

 private:
  void on_offsets(const msg::CalibrationOffsets& message);

  const std::string robot_id_;
  const std::string offsets_path_;
  const RobotCalibrationLinkOptions options_;

  mutable std::mutex offsets_mutex_;  // held while a new version is stored, so readings wait for it
  std::optional<offsets::RobotOffsets> offsets_;

  std::mutex command_mutex_;
  std::string session_id_;
  std::uint32_t command_id_ = 0;

  dds::CalibrationStatusWriter status_writer_;
  dds::CalibrationOffsetsReader offsets_reader_;  // last: its callback uses the members above
};

}  // namespace naoloop::sensing
