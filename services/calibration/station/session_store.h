// The station's record of a calibration session: every captured sample, on disk as it arrives.
//   <station_dir>/sessions/<robot_id>/<session_id>/wire/<index>.json  (each sample as it crossed the
//                                                                 wire, in its JSON view (json_codec.h):
//                                                                 what --resume and `naoloop solve
//                                                                 --session` read; one file per sample,
//                                                                 so a crash costs at most the one
//                                                                 being written)
//   <station_dir>/sessions/<robot_id>/<session_id>/images/<index>.png (the image each sample's
//                                                                 detection was made from, BGR)
//   <station_dir>/sessions/<robot_id>/<session_id>/before.json    (the parameters the robot ran with
//                                                                 before the session, for the report)
// Every file is written atomically: a crash leaves the previous complete set.
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "calibration/core/parameters.h"
#include "calibration/core/samples.h"
#include "platform/dds/messages.h"

namespace naoloop::station {

// The calibration parameters the robot ran with before a session (zero if it had no offsets), and
// where they come from, in words.
struct BeforeOffsets {
  calibration::ParamVector params_rad{};
  std::string label;
};

class SessionStore {
 public:
  SessionStore(const std::string& station_dir, const std::string& robot_id, const std::string& session_id);

  const std::string& dir() const { return dir_; }

  // Stores (or replaces) the sample of its pose index.
  void add(const msg::CalibrationSample& sample);
  // The wire samples stored so far, by pose index (loaded from disk on construction).
  const std::map<std::uint32_t, msg::CalibrationSample>& samples() const { return samples_; }
  // Each sample's `image` field names its stored image (relative to dir()) when there is one.
  calibration::SampleSet sample_set() const;

  // Stores (or replaces) the image of a pose index as PNG. Throws
  // std::runtime_error if it cannot be encoded or written.
  void add_image(std::uint32_t index, const cv::Mat& image);
  std::string image_path(std::uint32_t index) const;  // where the image of an index is (or would be)
  bool has_image(std::uint32_t index) const;
  // The stored image of an index; empty if there is none. Throws util::InputError naming the file if
  // it is damaged (a disk full, a killed copy): never half an image.
  cv::Mat image(std::uint32_t index) const;
  void set_before(const BeforeOffsets& before);
  std::optional<BeforeOffsets> before() const;  // nullopt if not stored (or unreadable)

 private:
  std::string dir_;
  std::string robot_id_;
  std::map<std::uint32_t, msg::CalibrationSample> samples_;
};

// The samples of the session stored in `session_dir` (<station_dir>/sessions/<robot>/<session>), in
// the solver's types, images named relative to it. Throws util::InputError naming the folder if it
// holds no stored session.
calibration::SampleSet read_session_samples(const std::string& session_dir);

// The newest session of a robot in the station directory, or "" if none.
std::string latest_session(const std::string& station_dir, const std::string& robot_id);

}  // namespace naoloop::station
