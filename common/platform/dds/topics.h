// The project's topics: name, type and QoS profile of each, written down once.
//
// Every robot-side type is keyed by robot id (images and detections also by camera), so one topic
// carries a whole team. Services name a TopicSpec; they never set QoS themselves.
#pragma once

#include <array>
#include <string_view>

namespace naoloop::dds {

struct TopicSpec {
  std::string_view name;            // DDS topic name
  std::string_view type_name;       // registered type name (IDL scoped name)
  std::string_view writer_profile;  // data_writer profile in config/dds/qos.xml
  std::string_view reader_profile;  // data_reader profile in config/dds/qos.xml
};

namespace topics {
inline constexpr TopicSpec kJointState{"naoloop/joint_state", "naoloop::msg::JointState",
                                       "sensor_stream_writer", "sensor_stream_reader"};
inline constexpr TopicSpec kInertialState{"naoloop/inertial_state", "naoloop::msg::InertialState",
                                          "sensor_stream_writer", "sensor_stream_reader"};
inline constexpr TopicSpec kCameraImage{"naoloop/camera_image", "naoloop::msg::CameraImage", "image_writer",
                                        "image_reader"};
inline constexpr TopicSpec kMarkerDetection{"naoloop/marker_detection", "naoloop::msg::MarkerDetection",
                                            "reliable_writer", "reliable_reader"};
inline constexpr TopicSpec kCalibrationCommand{
    "naoloop/calibration_command", "naoloop::msg::CalibrationCommand", "reliable_writer", "reliable_reader"};
inline constexpr TopicSpec kCalibrationSample{"naoloop/calibration_sample", "naoloop::msg::CalibrationSample",
                                              "samples_writer", "samples_reader"};
inline constexpr TopicSpec kCalibrationStatus{"naoloop/calibration_status", "naoloop::msg::CalibrationStatus",
                                              "reliable_writer", "reliable_reader"};
inline constexpr TopicSpec kCalibrationOffsets{
    "naoloop/calibration_offsets", "naoloop::msg::CalibrationOffsets", "offsets_writer", "offsets_reader"};
// Every solve's result, applied or not (same type as the offsets).
inline constexpr TopicSpec kCalibrationResult{
    "naoloop/calibration_result", "naoloop::msg::CalibrationOffsets", "offsets_writer", "offsets_reader"};
// The motion loop (idl/motion.idl). Commands are best effort, keep last: a late command is useless,
// the robot holds its last targets and a retransmission would only arrive later still.
inline constexpr TopicSpec kJointCommand{"naoloop/joint_command", "naoloop::msg::JointCommand",
                                         "command_stream_writer", "command_stream_reader"};
inline constexpr TopicSpec kFootPressure{"naoloop/foot_pressure", "naoloop::msg::FootPressure",
                                         "sensor_stream_writer", "sensor_stream_reader"};
// Requests are few and each matters (start cycles name when they apply): reliable, transient local.
inline constexpr TopicSpec kWalkRequest{"naoloop/walk_request", "naoloop::msg::WalkRequest",
                                        "walk_request_writer", "walk_request_reader"};
inline constexpr TopicSpec kStabilityState{"naoloop/stability_state", "naoloop::msg::StabilityState",
                                           "sensor_stream_writer", "sensor_stream_reader"};

// Team coordination (idl/team.idl). Each robot writes its own key; the simulator writes every
// robot's perception. GameControl: the latest per robot, durable, for late joiners and recorders.
inline constexpr TopicSpec kTeamState{"naoloop/team_state", "naoloop::msg::TeamState", "reliable_writer",
                                      "reliable_reader"};
inline constexpr TopicSpec kTeamDecision{"naoloop/team_decision", "naoloop::msg::TeamDecision",
                                         "reliable_writer", "reliable_reader"};
inline constexpr TopicSpec kTeamPerception{"naoloop/team_perception", "naoloop::msg::TeamPerception",
                                           "reliable_writer", "reliable_reader"};
inline constexpr TopicSpec kGameControl{"naoloop/game_control", "naoloop::msg::GameControl", "offsets_writer",
                                        "offsets_reader"};

// External pushes on a simulated robot (idl/motion.idl): reliable, volatile, keep last 16 per robot.
// A push is an event of the running simulation: one sent before the robot runs, or to a robot
// restarted since, must not apply, so nothing is kept for late joiners (`naoloop push` waits for
// the robot's reader instead).
inline constexpr TopicSpec kPushCommand{"naoloop/push_command", "naoloop::msg::PushCommand",
                                        "push_command_writer", "push_command_reader"};

inline constexpr std::array<TopicSpec, 18> kAll = {
    kJointState,        kInertialState,     kCameraImage,        kMarkerDetection,   kCalibrationCommand,
    kCalibrationSample, kCalibrationStatus, kCalibrationOffsets, kCalibrationResult, kJointCommand,
    kFootPressure,      kWalkRequest,       kStabilityState,     kTeamState,         kTeamDecision,
    kTeamPerception,    kGameControl,       kPushCommand};
}  // namespace topics

// The spec of a topic by its full name ("naoloop/joint_state") or short name ("joint_state");
// nullptr if unknown.
const TopicSpec* find_topic(std::string_view name);

}  // namespace naoloop::dds
