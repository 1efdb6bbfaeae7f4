// The station's record of a calibration session: every captured sample, on disk as it arrives.
//   <station_dir>/sessions/<robot_id>/<session_id>/samples.json   (the solver's samples format,
//                                                                 so `naoloop solve --samples` reads it)
//   <station_dir>/sessions/<robot_id>/<session_id>/wire/<index>.json  (the wire samples, for resuming)
// Every file is written atomically: a crash leaves the previous complete set.
#pragma once

#include <map>
#include <string>

#include "calibration/samples.h"
#include "dds/messages.h"

namespace naoloop::station {

class SessionStore {
 public:
  SessionStore(const std::string& station_dir, const std::string& robot_id, const std::string& session_id);

  const std::string& dir() const { return dir_; }

  // Stores (or replaces) the sample of its pose index and rewrites samples.json.
  void add(const msg::CalibrationSample& sample);
  // The wire samples stored so far, by pose index (loaded from disk on construction).
  const std::map<std::uint32_t, msg::CalibrationSample>& samples() const { return samples_; }
  calibration::SampleSet sample_set() const;

 private:
  std::string dir_;
  std::string robot_id_;
  std::map<std::uint32_t, msg::CalibrationSample> samples_;
};

// The newest session of a robot in the station directory, or "" if none.
std::string latest_session(const std::string& station_dir, const std::string& robot_id);

}  // namespace naoloop::station
