// The project's topics: name, type and QoS profile of each, written down once.
//
// Every robot-side type is keyed by robot id (images and detections also by camera), so one topic
// carries a whole team. Services name a topic of this file; they never set QoS themselves.
//
// Each topic is a `Topic<T>`: its type is the C++ type T of the wire-type list (wire_types.h), and
// its registered type name comes from T, so a topic cannot name a type it does not carry, and a
// typed writer or reader of another type does not compile on it.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "platform/dds/wire_types.h"

namespace naoloop::dds {

struct TopicSpec {
  std::string_view name;            // DDS topic name
  std::string_view type_name;       // registered type name (IDL scoped name)
  std::string_view writer_profile;  // data_writer profile in config/dds/qos.xml
  std::string_view reader_profile;  // data_reader profile in config/dds/qos.xml
};

// A topic whose type is fixed at compile time; usable wherever a TopicSpec is.
template <typename Message>
struct Topic : TopicSpec {
  using message_type = Message;
  constexpr Topic(std::string_view topic_name, std::string_view writer, std::string_view reader)
      : TopicSpec{topic_name, WireType<Message>::name, writer, reader} {}

  // A topic known only at run time (find_topic, a recording): throws std::invalid_argument unless
  // it carries Message.
  static Topic checked(const TopicSpec& spec) {
    if (spec.type_name != WireType<Message>::name) {
      throw std::invalid_argument("topic " + std::string(spec.name) + " carries " +
                                  std::string(spec.type_name) + ", not " +
                                  std::string(WireType<Message>::name));
    }
    return Topic(spec.name, spec.writer_profile, spec.reader_profile);
  }
};

namespace topics {
inline constexpr Topic<msg::JointState> kJointState{"naoloop/joint_state", "sensor_stream_writer",
                                                    "sensor_stream_reader"};
inline constexpr Topic<msg::InertialState> kInertialState{"naoloop/inertial_state", "sensor_stream_writer",
                                                          "sensor_stream_reader"};
inline constexpr Topic<msg::CameraImage> kCameraImage{"naoloop/camera_image", "image_writer", "image_reader"};
inline constexpr Topic<msg::MarkerDetection> kMarkerDetection{"naoloop/marker_detection", "reliable_writer",
                                                              "reliable_reader"};
inline constexpr Topic<msg::CalibrationCommand> kCalibrationCommand{"naoloop/calibration_command",
                                                                    "reliable_writer", "reliable_reader"};
inline constexpr Topic<msg::CalibrationSample> kCalibrationSample{"naoloop/calibration_sample",
                                                                  "samples_writer", "samples_reader"};
inline constexpr Topic<msg::CalibrationStatus> kCalibrationStatus{"naoloop/calibration_status",
                                                                  "reliable_writer", "reliable_reader"};
inline constexpr Topic<msg::CalibrationOffsets> kCalibrationOffsets{"naoloop/calibration_offsets",
                                                                    "offsets_writer", "offsets_reader"};
// Every solve's result, applied or not (same type as the offsets).
inline constexpr Topic<msg::CalibrationOffsets> kCalibrationResult{"naoloop/calibration_result",
                                                                   "offsets_writer", "offsets_reader"};
// The motion loop (idl/motion.idl). Commands are best effort, keep last: a late command is useless,
// the robot holds its last targets and a retransmission would only arrive later still.
inline constexpr Topic<msg::JointCommand> kJointCommand{"naoloop/joint_command", "command_stream_writer",
                                                        "command_stream_reader"};
inline constexpr Topic<msg::FootPressure> kFootPressure{"naoloop/foot_pressure", "sensor_stream_writer",
                                                        "sensor_stream_reader"};
// Requests are few and each matters (start cycles name when they apply): reliable, transient local.
inline constexpr Topic<msg::WalkRequest> kWalkRequest{"naoloop/walk_request", "walk_request_writer",
                                                      "walk_request_reader"};
inline constexpr Topic<msg::StabilityState> kStabilityState{"naoloop/stability_state", "sensor_stream_writer",
                                                            "sensor_stream_reader"};

// Team coordination (idl/team.idl). Each robot writes its own key; the simulator writes every
// robot's perception. GameControl: the latest per robot, durable, for late joiners and recorders.
inline constexpr Topic<msg::TeamState> kTeamState{"naoloop/team_state", "reliable_writer", "reliable_reader"};
inline constexpr Topic<msg::TeamDecision> kTeamDecision{"naoloop/team_decision", "reliable_writer",
                                                        "reliable_reader"};
inline constexpr Topic<msg::TeamPerception> kTeamPerception{"naoloop/team_perception", "reliable_writer",
                                                            "reliable_reader"};
inline constexpr Topic<msg::GameControl> kGameControl{"naoloop/game_control", "offsets_writer",
                                                      "offsets_reader"};

// External pushes on a simulated robot (idl/motion.idl): reliable, volatile, keep last 16 per robot.
// A push is an event of the running simulation: one sent before the robot runs, or to a robot
// restarted since, must not apply, so nothing is kept for late joiners (`naoloop push` waits for
// the robot's reader instead).
inline constexpr Topic<msg::PushCommand> kPushCommand{"naoloop/push_command", "push_command_writer",
                                                      "push_command_reader"};

// Self-localization (idl/localization.idl): each robot's latest pose estimate on its own key, best
// effort like every stream (the next estimate replaces a lost one).
inline constexpr Topic<msg::RobotPose> kRobotPose{"naoloop/robot_pose", "sensor_stream_writer",
                                                  "sensor_stream_reader"};
// Each robot's ball from its own sightings (idl/localization.idl), with each localized frame: a
// stream like the poses.
inline constexpr Topic<msg::BallEstimate> kBallEstimate{"naoloop/ball_estimate", "sensor_stream_writer",
                                                        "sensor_stream_reader"};
// The ball a robot's teammates told it (idl/localization.idl's BallEstimate, keyed by the robot that
// heard it), each team cycle: what its localization weighs its own ball sightings against.
inline constexpr Topic<msg::BallEstimate> kTeamBall{"naoloop/team_ball", "sensor_stream_writer",
                                                    "sensor_stream_reader"};
// The field features of each camera frame (keyed by robot and camera), a stream like the images.
inline constexpr Topic<msg::FieldFeatures> kFieldFeatures{"naoloop/field_features", "sensor_stream_writer",
                                                          "sensor_stream_reader"};
// The walking engine's odometry (idl/motion.idl), each cycle: a stream, the next sample replaces a
// lost one (it is a pose since start, not a delta).
inline constexpr Topic<msg::Odometry> kOdometry{"naoloop/odometry", "sensor_stream_writer",
                                                "sensor_stream_reader"};

inline constexpr std::array<TopicSpec, 23> kAll = {
    kJointState,         kInertialState,     kCameraImage,       kMarkerDetection,
    kCalibrationCommand, kCalibrationSample, kCalibrationStatus, kCalibrationOffsets,
    kCalibrationResult,  kJointCommand,      kFootPressure,      kWalkRequest,
    kStabilityState,     kTeamState,         kTeamDecision,      kTeamPerception,
    kGameControl,        kPushCommand,       kRobotPose,         kFieldFeatures,
    kOdometry,           kBallEstimate,      kTeamBall};
}  // namespace topics

// The spec of a topic by its full name ("naoloop/joint_state") or short name ("joint_state");
// nullptr if unknown.
const TopicSpec* find_topic(std::string_view name);

}  // namespace naoloop::dds
