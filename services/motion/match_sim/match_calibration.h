// The calibration before kick-off (`naoloop sim-match --calibration station`): the team's station
// calibrates every robot in turn through the usual DDS path (as `naoloop demo` does one robot) and
// its solver stays up through the match, keeping each accepted result on the durable offsets topic
// (naoloop/calibration_offsets), from which every robot's own naoloop-sensing and
// naoloop-field-features take theirs, as on a real team.
//
// Per robot k (nao-k, k = 1..N), in turn:
//   the calibration rig's robot starts: naoloop-marker-detection, then naoloop-sensing --backend sim
//   (the template robot, 100 Hz) whose hidden parameters are exactly those of the world's robot k
//   (match_world::hidden_parameters(seed, k - 1)), written to a file that only that process reads
//   -> the station's session (station::run_calibration_session: the dense pose set, apply) through
//   the station's naoloop-calibration-solver -> the rig's two processes stop.
//   The solver accepts or rejects the result; only an accepted one is published on the offsets
//   topic (a rejected robot plays uncorrected, as with --calibration none).
// Simulated time: the rig robot's motion cycles (the sequence numbers of its naoloop/joint_state,
// one per 10 ms cycle), from the first one the station hears to the last one heard when the session
// has ended (the robot runs on the new offsets, or the rejection); summed over the robots. The
// robots' start-up (process start, DDS discovery) is not in it.
// The judge's part, after each session: how far each camera's orientation in the torso, as the
// robot's software believes it with the station's offsets (head offsets and camera correction),
// is from the true one (match_calibration.cpp). The station never reads the hidden parameters.
// Every wait is bounded (the session's timeouts); every process is stopped (SIGINT, then SIGKILL).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/dds/participant.h"
#include "platform/launch/service_launch.h"
#include "platform/util/child_process.h"
#include "platform/util/stop_signal.h"

namespace naoloop::match_sim {

struct MatchCalibrationConfig {
  int robots = 5;
  std::uint64_t seed = 1;  // the world's: robot k's hidden parameters
  std::string work_dir;    // the station's archive and sessions, the rig robots' files (emptied first)
  // Every leg and head joint reaches each pose from this far below (the session's approach_rad:
  // the gears' backlash on a known side); 0 moves straight there.
  double approach_rad = 2.0 * M_PI / 180.0;
  launch::ChildDds dds;
};

struct RobotCalibration {
  std::string id;
  bool accepted = false;  // the solver accepted the result and the robot confirmed it runs on it
  std::string verdict;    // the solver's, or why the session failed
  double seconds = 0.0;   // simulated, as counted above
  int samples = 0;
  int retaken = 0;
  double rms_reprojection_px = 0.0;
  double camera_error_deg = 0.0;  // the judge's: the worse camera's believed orientation against the truth
};

struct MatchCalibrationResult {
  double seconds = 0.0;  // simulated, every robot's summed
  int robots_accepted = 0;
  std::vector<RobotCalibration> robots;
  bool interrupted = false;
};

class MatchCalibrationStation {
 public:
  // Starts the station's naoloop-calibration-solver; throws std::runtime_error if it cannot start.
  explicit MatchCalibrationStation(const MatchCalibrationConfig& config);
  ~MatchCalibrationStation();
  MatchCalibrationStation(const MatchCalibrationStation&) = delete;
  MatchCalibrationStation& operator=(const MatchCalibrationStation&) = delete;

  // Calibrates every robot in turn on `participant` (the match's); a robot whose session fails is
  // counted as not accepted and the next one is calibrated. A stop ends it after the current session.
  MatchCalibrationResult calibrate_team(dds::Participant& participant, const util::StopSignal& stop);
  // The solver, if it has ended ("station naoloop-calibration-solver: exited with code 1"), else "".
  std::string ended();
  // Stops the solver (SIGINT, 5 s, then SIGKILL).
  void stop();

 private:
  RobotCalibration calibrate(dds::Participant& participant, int robot, const util::StopSignal& stop,
                             bool& interrupted);

  MatchCalibrationConfig config_;
  std::string bin_;
  std::unique_ptr<util::ChildProcess> solver_;
};

// The JSON's "calibration" section: mode, seconds, robots_accepted (and with a station, each robot).
nlohmann::ordered_json calibration_json(const std::string& mode, const MatchCalibrationResult& result);

}  // namespace naoloop::match_sim
