// The station's front end of one calibration session (the `naoloop calibrate` workflow):
//   find the robot -> check that the marker is visible -> for each planned pose: command it (every
//   joint approaching from the same side), wait until the robot has settled, capture a synchronised sample
//   (joint state, inertial state and a detection from the same instant; samples taken while moving or with a
//   poor detection are rejected and retaken), store it on disk, publish it -> FINISH -> wait for the solver's
//   result
//   -> (apply) wait until the robot runs on the new offsets.
// A session interrupted (Ctrl-C, crash) continues with `resume`: stored samples are published
// again and their poses skipped. A stop (the front end's stop signal: Ctrl-C, SIGTERM) sends ABORT,
// so the robot returns to its standing pose.
// For the report, the session also keeps the image each accepted detection was made from (the
// robot's camera image with the detection's image stamp, stored as PNG beside the sample) and the
// offsets the robot ran with before the session (session_store.h).
#pragma once

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration/core/parameters.h"
#include "calibration/offsets/offsets_archive.h"
#include "calibration/pose_planning/pose_file.h"
#include "platform/dds/messages.h"
#include "platform/util/stop_signal.h"

namespace naoloop::station {

struct SessionOptions {
  std::string robot_id;
  std::vector<pose_planning::PlannedPose> poses;
  bool apply = false;
  bool resume = false;
  std::string station_dir;  // empty: offsets::default_station_dir()
  std::string session_id;   // empty: a new one (or the latest one with resume)
  // The station's identity, carried by every command and sample: only the solver started with the
  // same --station-id solves the session (offsets::default_station_id(), as the solver's default).
  std::string station_id = offsets::default_station_id();
  double robot_timeout_s = 20.0;
  double settle_timeout_s = 40.0;
  double detection_timeout_s = 20.0;
  double result_timeout_s = 300.0;
  int max_attempts = 5;       // detections tried per pose before giving up
  double min_quality = 0.5;   // detector quality needed for a sample
  double max_sync_s = 0.015;  // joint / inertial reading to image stamp, at most
  // Every leg and head joint approaches its target from the side its pose says (PlannedPose::
  // approach_sign; +1: first to target - approach, from below, then on to the target in the same
  // motion: CalibrationCommand::joint_approach_rad), so the gears' backlash rests on a known side in
  // every sample (recorded in it); 0 moves straight to the target.
  double approach_rad = 2.0 * M_PI / 180.0;
  // Subscribe to the robot's camera images and store each sample's image beside it (for the
  // report); off: only the detections cross the network.
  bool keep_images = true;
  std::function<void(const std::string&)> progress;  // one line per step, for people
  // Called every few milliseconds in every wait of the session; ends the session by throwing (a
  // front end that started the services throws util::ChildEnded when one of them has died).
  std::function<void()> check;
};

struct SessionOutcome {
  std::string session_id;
  msg::CalibrationOffsets result;  // the solver's result
  bool applied = false;            // the robot runs on the result's offsets (version, station and stamp)
  int samples = 0;
  int retaken = 0;  // captures rejected and taken again
  double wall_s = 0.0;
  std::string station_dir;  // resolved (options.station_dir or the default)
  std::string session_dir;  // where the session's samples and images are stored
  int images = 0;           // samples stored with their image
  // The parameters the robot ran with before the session (zero if none), for the report.
  calibration::ParamVector before_rad{};
  std::string before_label;
};

struct SessionInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws std::runtime_error for a robot that does not answer, a marker that is not visible or a
// pose that cannot be captured; SessionInterrupted once `stop` is requested (every wait of the
// session watches it) and whatever `check` throws (the robot has been sent ABORT in both cases).
SessionOutcome run_calibration_session(dds::Participant& participant, const SessionOptions& options,
                                       const util::StopSignal& stop);

}  // namespace naoloop::station
