// JSON views of the wire types, one `to_json` per type, for `naoloop echo`, the recorder's and
// `naoloop bag`'s exports, the station's session files and logs. Every type of the wire-type list
// (wire_types.h) has one; `json_view` shows any of them the same way.
// Joint arrays are printed as objects keyed by joint name (wire order kept); image bytes are
// summarised by their count unless asked for.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

#include "platform/dds/messages.h"

namespace naoloop::dds {

// idl/robot_state.idl, idl/camera.idl, idl/marker.idl, idl/calibration.idl
nlohmann::ordered_json to_json(const msg::JointState& m);
nlohmann::ordered_json to_json(const msg::InertialState& m);
nlohmann::ordered_json to_json(const msg::CameraImage& m, bool with_data = false);
nlohmann::ordered_json to_json(const msg::MarkerDetection& m);
nlohmann::ordered_json to_json(const msg::CalibrationPose& m);
nlohmann::ordered_json to_json(const msg::CalibrationCommand& m);
nlohmann::ordered_json to_json(const msg::CalibrationSample& m);
nlohmann::ordered_json to_json(const msg::CalibrationStatus& m);
nlohmann::ordered_json to_json(const msg::CalibrationOffsets& m);
// idl/motion.idl
nlohmann::ordered_json to_json(const msg::JointCommand& m);
nlohmann::ordered_json to_json(const msg::FootPressure& m);
nlohmann::ordered_json to_json(const msg::WalkRequest& m);
nlohmann::ordered_json to_json(const msg::StabilityState& m);
nlohmann::ordered_json to_json(const msg::PushCommand& m);
nlohmann::ordered_json to_json(const msg::Odometry& m);
// idl/team.idl (team_json.cpp)
nlohmann::ordered_json to_json(const msg::TeamState& m);
nlohmann::ordered_json to_json(const msg::TeamDecision& m);
nlohmann::ordered_json to_json(const msg::TeamPerception& m);
nlohmann::ordered_json to_json(const msg::GameControl& m);
// idl/localization.idl (team_json.cpp)
nlohmann::ordered_json to_json(const msg::RobotPose& m);
nlohmann::ordered_json to_json(const msg::FieldFeatures& m);
nlohmann::ordered_json to_json(const msg::BallEstimate& m);

// The inverse of to_json(CalibrationSample), for the station's session files (wire/NNNN.json);
// files older than station_id and approach_sign are read as well. Throws util::InputError naming
// `source` for a field out of its type's range, nlohmann::json::exception for a missing one.
msg::CalibrationSample calibration_sample_from_json(const nlohmann::json& j, const std::string& source);

const char* motion_mode_name(msg::MotionMode mode);
const char* support_foot_name(msg::SupportFoot foot);
const char* camera_name(msg::CameraId camera);
const char* team_role_name(msg::TeamRole role);  // "GoalKeeper", ..., "None" (common/team/core's names)
const char* field_feature_type_name(msg::FieldFeatureType type);  // "line", "L", "T", "X", ..., "ball"

// The view of any wire type; `with_image_data` adds an image's bytes (CameraImage only).
template <typename Message>
nlohmann::ordered_json json_view(const Message& m, bool with_image_data = false) {
  if constexpr (std::is_same_v<Message, msg::CameraImage>) {
    return to_json(m, with_image_data);
  } else {
    (void)with_image_data;
    return to_json(m);
  }
}

// A reader on any project topic that hands each sample over as JSON (on the listener thread).
class JsonReader {
 public:
  virtual ~JsonReader() = default;
  virtual int matched_writers() const = 0;
};

using JsonCallback = std::function<void(const nlohmann::ordered_json&)>;

// Throws std::invalid_argument for a topic whose type is not one of the project's.
std::unique_ptr<JsonReader> make_json_reader(Participant& participant, const TopicSpec& spec,
                                             JsonCallback callback, bool with_image_data = false);

}  // namespace naoloop::dds
