// DDS samples (their CDR bytes) to Foxglove-native messages: the one conversion `naoloop view`
// streams and `naoloop record --foxglove` writes into recordings.
//
//   naoloop::msg::CameraImage       -> foxglove/camera/<robot>/<cam>/image     (image_messages.h)
//   naoloop::msg::MarkerDetection   -> foxglove/camera/<robot>/<cam>/corners
//   naoloop::msg::TeamState         -> foxglove/field                          (field_scene.h)
//   naoloop::msg::TeamDecision      -> foxglove/field
//   naoloop::msg::CalibrationStatus -> foxglove/calibration/progress and /log  (calibration_messages.h)
//   naoloop::msg::CalibrationOffsets on naoloop/calibration_result -> foxglove/calibration/residuals
//
// The converter keeps the field scene (the team's last states and decisions) and owns the native
// channels it made; channels named after robot ids are bounded (kMaxChannels), since the ids come
// off the wire. Not thread-safe: one caller at a time.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "platform/foxglove/field_scene.h"
#include "platform/foxglove/native_channel.h"

namespace naoloop::foxglove {

class NativeConverter {
 public:
  static constexpr std::size_t kMaxChannels = 256;

  // Called for each message a sample gives.
  using Sink = std::function<void(const NativeMessage&)>;
  // Asked before a message is built: false skips it (nobody watches that channel). Building an
  // image's message costs its base64 encoding.
  using Wanted = std::function<bool(const NativeChannel&)>;

  // True if samples of this DDS topic give native messages.
  static bool converts(std::string_view topic);

  // Decodes the sample `cdr` of `topic` (a catalogue topic, "naoloop/camera_image") and passes the
  // messages it gives to `sink`. Returns false if the bytes do not decode as the topic's type.
  bool convert(std::string_view topic, const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
               const Sink& sink);

  // Samples whose native channel was refused because kMaxChannels were made.
  std::uint64_t channels_refused() const { return channels_refused_; }

 private:
  bool convert_topic(std::string_view topic, const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                     const Sink& sink);
  const NativeChannel* channel(const std::string& topic, const char* schema_name, std::string (*schema)());
  void emit(const NativeChannel* channel, const Wanted& wanted, const Sink& sink,
            const std::function<std::string()>& build);

  bool convert_image(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted, const Sink& sink);
  bool convert_detection(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted, const Sink& sink);
  bool convert_team_state(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted, const Sink& sink);
  bool convert_team_decision(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                             const Sink& sink);
  bool convert_status(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted, const Sink& sink);
  bool convert_result(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted, const Sink& sink);

  std::map<std::string, std::unique_ptr<NativeChannel>> channels_;
  FieldScene scene_;
  std::uint64_t scene_stamp_ns_ = 0;
  std::uint64_t channels_refused_ = 0;
};

}  // namespace naoloop::foxglove
