#include "platform/foxglove/native_converter.h"

#include <algorithm>
#include <new>

#include "calibration.h"
#include "camera.h"
#include "marker.h"
#include "platform/dds/topics.h"
#include "platform/foxglove/calibration_messages.h"
#include "platform/foxglove/channel_names.h"
#include "platform/foxglove/image_messages.h"
#include "platform/foxglove/json_schemas.h"
#include "platform/recording/cdr_decode.h"
#include "team.h"

namespace naoloop::foxglove {

namespace topics = dds::topics;

bool NativeConverter::converts(std::string_view topic) {
  return topic == topics::kCameraImage.name || topic == topics::kMarkerDetection.name ||
         topic == topics::kTeamState.name || topic == topics::kTeamDecision.name ||
         topic == topics::kCalibrationStatus.name || topic == topics::kCalibrationResult.name;
}

bool NativeConverter::convert(std::string_view topic, const std::uint8_t* cdr, std::size_t size,
                              const Wanted& wanted, const Sink& sink) {
  if (topic == topics::kCameraImage.name) return convert_image(cdr, size, wanted, sink);
  if (topic == topics::kMarkerDetection.name) return convert_detection(cdr, size, wanted, sink);
  if (topic == topics::kTeamState.name) return convert_team_state(cdr, size, wanted, sink);
  if (topic == topics::kTeamDecision.name) return convert_team_decision(cdr, size, wanted, sink);
  if (topic == topics::kCalibrationStatus.name) return convert_status(cdr, size, wanted, sink);
  if (topic == topics::kCalibrationResult.name) return convert_result(cdr, size, wanted, sink);
  return true;  // a topic without native channels
}

const NativeChannel* NativeConverter::channel(const std::string& topic, const char* schema_name,
                                              std::string (*schema)()) {
  auto it = channels_.find(topic);
  if (it != channels_.end()) {
    // One topic, one schema: a JPEG after raw frames on the same camera keeps the first schema.
    return it->second->schema_name == schema_name ? it->second.get() : nullptr;
  }
  if (channels_.size() >= kMaxChannels) {
    ++channels_refused_;
    return nullptr;
  }
  auto made = std::make_unique<NativeChannel>(NativeChannel{topic, schema_name, schema()});
  return channels_.emplace(topic, std::move(made)).first->second.get();
}

void NativeConverter::emit(const NativeChannel* channel, const Wanted& wanted, const Sink& sink,
                           const std::function<std::string()>& build) {
  if (channel == nullptr || (wanted && !wanted(*channel))) return;
  NativeMessage message{channel, build()};
  if (!message.json.empty()) sink(message);
}

bool NativeConverter::convert_image(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                                    const Sink& sink) {
  msg::CameraImage image;
  if (!recording::decode_cdr(cdr, size, image)) return false;
  const bool jpeg = image.format() == msg::PIXEL_JPEG;
  const auto* c = channel(camera_image_topic(image.robot_id(), static_cast<int>(image.camera())),
                          image_schema_name(image), jpeg ? &compressed_image_schema : &raw_image_schema);
  emit(c, wanted, sink, [&] { return image_json(image); });
  return true;
}

bool NativeConverter::convert_detection(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                                        const Sink& sink) {
  msg::MarkerDetection detection;
  if (!recording::decode_cdr(cdr, size, detection)) return false;
  const auto* c = channel(camera_corners_topic(detection.robot_id(), static_cast<int>(detection.camera())),
                          "foxglove.ImageAnnotations", &image_annotations_schema);
  emit(c, wanted, sink, [&] { return corners_json(detection); });
  return true;
}

bool NativeConverter::convert_team_state(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                                         const Sink& sink) {
  msg::TeamState state;
  if (!recording::decode_cdr(cdr, size, state)) return false;
  scene_.update(state);
  scene_stamp_ns_ = std::max(scene_stamp_ns_, state.stamp_ns());
  const auto* c = channel(std::string(kFieldTopic), "foxglove.SceneUpdate", &scene_update_schema);
  emit(c, wanted, sink, [&] { return scene_.scene_json(scene_stamp_ns_); });
  return true;
}

bool NativeConverter::convert_team_decision(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                                            const Sink& sink) {
  msg::TeamDecision decision;
  if (!recording::decode_cdr(cdr, size, decision)) return false;
  scene_.update(decision);
  scene_stamp_ns_ = std::max(scene_stamp_ns_, decision.stamp_ns());
  const auto* c = channel(std::string(kFieldTopic), "foxglove.SceneUpdate", &scene_update_schema);
  emit(c, wanted, sink, [&] { return scene_.scene_json(scene_stamp_ns_); });
  return true;
}

bool NativeConverter::convert_status(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                                     const Sink& sink) {
  msg::CalibrationStatus status;
  if (!recording::decode_cdr(cdr, size, status)) return false;
  const auto* progress = channel(std::string(kCalibrationProgressTopic), "naoloop.CalibrationProgress",
                                 &calibration_progress_schema);
  emit(progress, wanted, sink, [&] { return progress_json(status); });
  const auto* log = channel(std::string(kCalibrationLogTopic), "foxglove.Log", &log_schema);
  emit(log, wanted, sink, [&] { return log_json(status); });
  return true;
}

bool NativeConverter::convert_result(const std::uint8_t* cdr, std::size_t size, const Wanted& wanted,
                                     const Sink& sink) {
  msg::CalibrationOffsets result;
  if (!recording::decode_cdr(cdr, size, result)) return false;
  const auto* c = channel(std::string(kCalibrationResidualsTopic), "naoloop.CalibrationResiduals",
                          &calibration_residuals_schema);
  emit(c, wanted, sink, [&] { return residuals_json(result); });
  return true;
}

}  // namespace naoloop::foxglove
