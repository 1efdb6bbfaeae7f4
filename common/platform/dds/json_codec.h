// JSON views of the wire types, for `naoloop echo`, exports and logs.
// Joint arrays are printed as objects keyed by joint name (wire order kept); image bytes are
// summarised by their count unless asked for.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "platform/dds/messages.h"

namespace naoloop::dds {

nlohmann::ordered_json to_json(const msg::JointState& m);
nlohmann::ordered_json to_json(const msg::InertialState& m);
nlohmann::ordered_json to_json(const msg::CameraImage& m, bool with_data = false);
nlohmann::ordered_json to_json(const msg::MarkerDetection& m);
nlohmann::ordered_json to_json(const msg::CalibrationPose& m);
nlohmann::ordered_json to_json(const msg::CalibrationCommand& m);
nlohmann::ordered_json to_json(const msg::CalibrationSample& m);
nlohmann::ordered_json to_json(const msg::CalibrationStatus& m);
nlohmann::ordered_json to_json(const msg::CalibrationOffsets& m);
// The motion loop's types (motion_json.cpp).
nlohmann::ordered_json to_json(const msg::JointCommand& m);
nlohmann::ordered_json to_json(const msg::FootPressure& m);
nlohmann::ordered_json to_json(const msg::WalkRequest& m);
nlohmann::ordered_json to_json(const msg::StabilityState& m);
nlohmann::ordered_json to_json(const msg::PushCommand& m);
const char* motion_mode_name(msg::MotionMode mode);
const char* support_foot_name(msg::SupportFoot foot);

const char* camera_name(msg::CameraId camera);

// A reader on any project topic that hands each sample over as JSON (on the listener thread).
class JsonReader {
 public:
  virtual ~JsonReader() = default;
  virtual int matched_writers() const = 0;
};

using JsonCallback = std::function<void(const nlohmann::ordered_json&)>;

// Throws std::invalid_argument for a topic that is not one of the project's.
std::unique_ptr<JsonReader> make_json_reader(Participant& participant, const TopicSpec& spec,
                                             JsonCallback callback, bool with_image_data = false);

}  // namespace naoloop::dds
