#include "platform/dds/json_codec.h"

#include <stdexcept>
#include <string_view>
#include <vector>

#include "platform/config/json_integer.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::dds {
namespace {

using json = nlohmann::ordered_json;

template <typename Array>
json joints_object(const Array& values) {
  json out = json::object();
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) out[std::string(robot::kJointNames[i])] = values[i];
  return out;
}

template <typename Array>
json array(const Array& values) {
  return json(std::vector<double>(values.begin(), values.end()));
}

const char* action_name(msg::CalibrationAction a) {
  switch (a) {
    case msg::ACTION_MOVE_TO_POSE:
      return "move_to_pose";
    case msg::ACTION_CAPTURE:
      return "capture";
    case msg::ACTION_ABORT:
      return "abort";
    case msg::ACTION_FINISH:
      return "finish";
  }
  return "unknown";
}

const char* state_name(msg::CalibrationState s) {
  switch (s) {
    case msg::STATE_IDLE:
      return "idle";
    case msg::STATE_MOVING:
      return "moving";
    case msg::STATE_SETTLING:
      return "settling";
    case msg::STATE_CAPTURING:
      return "capturing";
    case msg::STATE_SOLVING:
      return "solving";
    case msg::STATE_DONE:
      return "done";
    case msg::STATE_FAILED:
      return "failed";
    case msg::STATE_ABORTED:
      return "aborted";
  }
  return "unknown";
}

const char* format_name(msg::PixelFormat f) {
  switch (f) {
    case msg::PIXEL_YUV422:
      return "yuv422";
    case msg::PIXEL_BGR8:
      return "bgr8";
    case msg::PIXEL_MONO8:
      return "mono8";
    case msg::PIXEL_JPEG:
      return "jpeg";
  }
  return "unknown";
}

msg::CameraId camera_from_name(const std::string& name) {
  return name == "top" ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM;
}

template <typename Message>
class TypedJsonReader final : public JsonReader {
 public:
  TypedJsonReader(Participant& participant, const TopicSpec& spec, JsonCallback callback,
                  bool with_image_data)
      : reader_(participant, Topic<Message>::checked(spec),
                [callback = std::move(callback), with_image_data](const Message& message, const auto&) {
                  callback(json_view(message, with_image_data));
                }) {}
  int matched_writers() const override { return reader_.matched_writers(); }

 private:
  TypedReader<Message, typename WireType<Message>::PubSubType> reader_;
};

// One entry per wire type (wire_types.h): its name and how to read its topics as JSON.
struct JsonType {
  std::string_view type_name;
  std::unique_ptr<JsonReader> (*make)(Participant&, const TopicSpec&, JsonCallback, bool with_image_data);
};

template <typename Message>
std::unique_ptr<JsonReader> make(Participant& participant, const TopicSpec& spec, JsonCallback callback,
                                 bool with_image_data) {
  return std::make_unique<TypedJsonReader<Message>>(participant, spec, std::move(callback), with_image_data);
}

#define NAOLOOP_JSON_TYPE(Type) JsonType{WireType<msg::Type>::name, &make<msg::Type>},
constexpr JsonType kJsonTypes[] = {NAOLOOP_WIRE_TYPES(NAOLOOP_JSON_TYPE)};
#undef NAOLOOP_JSON_TYPE

}  // namespace

const char* camera_name(msg::CameraId camera) { return camera == msg::CAMERA_TOP ? "top" : "bottom"; }

nlohmann::ordered_json to_json(const msg::JointState& m) {
  return {{"robot_id", m.robot_id()},
          {"stamp_ns", m.stamp_ns()},
          {"sequence_number", m.sequence_number()},
          {"position_rad", joints_object(m.position_rad())},
          {"raw_position_rad", joints_object(m.raw_position_rad())},
          {"commanded_rad", joints_object(m.commanded_rad())},
          {"current_a", joints_object(m.current_a())},
          {"temperature_c", joints_object(m.temperature_c())},
          {"offsets_version", m.offsets_version()},
          {"offsets_station_id", m.offsets_station_id()},
          {"offsets_stamp_ns", m.offsets_stamp_ns()},
          {"moving", m.moving()},
          {"stiffness", joints_object(m.stiffness())}};
}

nlohmann::ordered_json to_json(const msg::InertialState& m) {
  return {{"robot_id", m.robot_id()},
          {"stamp_ns", m.stamp_ns()},
          {"sequence_number", m.sequence_number()},
          {"torso_roll_rad", m.torso_roll_rad()},
          {"torso_pitch_rad", m.torso_pitch_rad()},
          {"raw_torso_roll_rad", m.raw_torso_roll_rad()},
          {"raw_torso_pitch_rad", m.raw_torso_pitch_rad()},
          {"offsets_version", m.offsets_version()},
          {"gyro_rad_s", array(m.gyro_rad_s())},
          {"accel_m_s2", array(m.accel_m_s2())}};
}

nlohmann::ordered_json to_json(const msg::CameraImage& m, bool with_data) {
  json out = {{"robot_id", m.robot_id()},          {"camera", camera_name(m.camera())},
              {"stamp_ns", m.stamp_ns()},          {"sequence_number", m.sequence_number()},
              {"width_px", m.width_px()},          {"height_px", m.height_px()},
              {"format", format_name(m.format())}, {"data_bytes", m.data().size()}};
  if (with_data) out["data"] = m.data();
  return out;
}

nlohmann::ordered_json to_json(const msg::MarkerDetection& m) {
  json corners = json::array();
  for (const auto& c : m.corners())
    corners.push_back({{"id", c.id()}, {"u_px", c.u_px()}, {"v_px", c.v_px()}});
  return {{"robot_id", m.robot_id()},
          {"camera", camera_name(m.camera())},
          {"image_stamp_ns", m.image_stamp_ns()},
          {"image_sequence_number", m.image_sequence_number()},
          {"width_px", m.width_px()},
          {"height_px", m.height_px()},
          {"found", m.found()},
          {"quality", m.quality()},
          {"corners", corners}};
}

nlohmann::ordered_json to_json(const msg::CalibrationPose& m) {
  return {{"torso_roll_rad", m.torso_roll_rad()}, {"torso_pitch_rad", m.torso_pitch_rad()},
          {"torso_yaw_rad", m.torso_yaw_rad()},   {"head_yaw_rad", m.head_yaw_rad()},
          {"head_pitch_rad", m.head_pitch_rad()}, {"camera", camera_name(m.camera())}};
}

nlohmann::ordered_json to_json(const msg::CalibrationCommand& m) {
  return {{"robot_id", m.robot_id()},
          {"session_id", m.session_id()},
          {"station_id", m.station_id()},
          {"command_id", m.command_id()},
          {"action", action_name(m.action())},
          {"pose", to_json(m.pose())},
          {"joint_target_rad", joints_object(m.joint_target_rad())},
          {"joint_approach_rad", joints_object(m.joint_approach_rad())},
          {"apply_offsets", m.apply_offsets()},
          {"stamp_ns", m.stamp_ns()}};
}

nlohmann::ordered_json to_json(const msg::CalibrationSample& m) {
  return {{"robot_id", m.robot_id()},
          {"session_id", m.session_id()},
          {"station_id", m.station_id()},
          {"sample_index", m.sample_index()},
          {"stamp_ns", m.stamp_ns()},
          {"pose", to_json(m.pose())},
          {"joint_position_rad", joints_object(m.joint_position_rad())},
          {"torso_roll_rad", m.torso_roll_rad()},
          {"torso_pitch_rad", m.torso_pitch_rad()},
          {"detection", to_json(m.detection())},
          {"approach_sign", m.approach_sign()}};
}

nlohmann::ordered_json to_json(const msg::CalibrationStatus& m) {
  return {{"robot_id", m.robot_id()},
          {"session_id", m.session_id()},
          {"source", m.source()},
          {"state", state_name(m.state())},
          {"command_id", m.command_id()},
          {"samples_done", m.samples_done()},
          {"samples_total", m.samples_total()},
          {"message", m.message()},
          {"stamp_ns", m.stamp_ns()}};
}

nlohmann::ordered_json to_json(const msg::CalibrationOffsets& m) {
  json params = json::array();
  for (const auto& p : m.parameters()) {
    params.push_back({{"name", p.name()}, {"value_rad", p.value_rad()}, {"stddev_rad", p.stddev_rad()}});
  }
  return {{"robot_id", m.robot_id()},
          {"version", m.version()},
          {"session_id", m.session_id()},
          {"station_id", m.station_id()},
          {"stamp_ns", m.stamp_ns()},
          {"joint_offset_rad", joints_object(m.joint_offset_rad())},
          {"joint_stddev_rad", joints_object(m.joint_stddev_rad())},
          {"camera_top_rpy_rad", array(m.camera_top_rpy_rad())},
          {"camera_bottom_rpy_rad", array(m.camera_bottom_rpy_rad())},
          {"camera_top_stddev_rad", array(m.camera_top_stddev_rad())},
          {"camera_bottom_stddev_rad", array(m.camera_bottom_stddev_rad())},
          {"inertial_offset_rad", array(m.inertial_offset_rad())},
          {"inertial_stddev_rad", array(m.inertial_stddev_rad())},
          {"parameters", params},
          {"rms_reprojection_px", m.rms_reprojection_px()},
          {"max_reprojection_px", m.max_reprojection_px()},
          {"samples", m.samples()},
          {"accepted", m.accepted()},
          {"verdict", m.verdict()}};
}

msg::CalibrationSample calibration_sample_from_json(const nlohmann::json& j, const std::string& source) {
  msg::CalibrationSample m;
  m.robot_id(j.at("robot_id").get<std::string>());
  m.session_id(j.at("session_id").get<std::string>());
  if (j.contains("station_id"))
    m.station_id(j.at("station_id").get<std::string>());  // older sessions lack it
  m.sample_index(config::json_integer<std::uint32_t>(j.at("sample_index"), source, "sample_index"));
  m.stamp_ns(config::json_integer<std::uint64_t>(j.at("stamp_ns"), source, "stamp_ns"));
  const nlohmann::json& p = j.at("pose");
  msg::CalibrationPose pose;
  pose.torso_roll_rad(p.at("torso_roll_rad").get<double>());
  pose.torso_pitch_rad(p.at("torso_pitch_rad").get<double>());
  pose.torso_yaw_rad(p.at("torso_yaw_rad").get<double>());
  pose.head_yaw_rad(p.at("head_yaw_rad").get<double>());
  pose.head_pitch_rad(p.at("head_pitch_rad").get<double>());
  pose.camera(camera_from_name(p.at("camera").get<std::string>()));
  m.pose(pose);
  std::array<double, robot::kNumJoints> q{};
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    q[i] = j.at("joint_position_rad").at(std::string(robot::kJointNames[i])).get<double>();
  }
  m.joint_position_rad(q);
  m.torso_roll_rad(j.at("torso_roll_rad").get<double>());
  m.torso_pitch_rad(j.at("torso_pitch_rad").get<double>());
  const nlohmann::json& d = j.at("detection");
  msg::MarkerDetection det;
  det.robot_id(d.at("robot_id").get<std::string>());
  det.camera(camera_from_name(d.at("camera").get<std::string>()));
  det.image_stamp_ns(
      config::json_integer<std::uint64_t>(d.at("image_stamp_ns"), source, "detection.image_stamp_ns"));
  det.image_sequence_number(config::json_integer<std::uint64_t>(d.at("image_sequence_number"), source,
                                                                "detection.image_sequence_number"));
  det.width_px(config::json_integer<std::uint32_t>(d.at("width_px"), source, "detection.width_px"));
  det.height_px(config::json_integer<std::uint32_t>(d.at("height_px"), source, "detection.height_px"));
  det.found(d.at("found").get<bool>());
  det.quality(d.at("quality").get<double>());
  std::vector<msg::MarkerCorner> corners;
  const nlohmann::json& stored_corners = d.at("corners");
  for (std::size_t k = 0; k < stored_corners.size(); ++k) {
    const nlohmann::json& c = stored_corners.at(k);
    msg::MarkerCorner corner;
    corner.id(config::json_integer<std::uint32_t>(c.at("id"), source,
                                                  "detection.corners[" + std::to_string(k) + "].id"));
    corner.u_px(c.at("u_px").get<double>());
    corner.v_px(c.at("v_px").get<double>());
    corners.push_back(corner);
  }
  det.corners(corners);
  m.detection(det);
  if (j.contains("approach_sign")) {  // older sessions: none
    m.approach_sign(
        config::json_integer<std::int16_t>(j.at("approach_sign"), source, "approach_sign", -1, 1));
  }
  return m;
}

std::unique_ptr<JsonReader> make_json_reader(Participant& participant, const TopicSpec& spec,
                                             JsonCallback callback, bool with_image_data) {
  for (const JsonType& t : kJsonTypes) {
    if (t.type_name == spec.type_name) return t.make(participant, spec, std::move(callback), with_image_data);
  }
  throw std::invalid_argument("no JSON reader for topic " + std::string(spec.name));
}

// --- idl/motion.idl ---

const char* motion_mode_name(msg::MotionMode mode) {
  switch (mode) {
    case msg::MOTION_STAND:
      return "stand";
    case msg::MOTION_WALK:
      return "walk";
    case msg::MOTION_KICK:
      return "kick";
  }
  return "unknown";
}

const char* support_foot_name(msg::SupportFoot foot) {
  switch (foot) {
    case msg::SUPPORT_BOTH:
      return "both";
    case msg::SUPPORT_LEFT:
      return "left";
    case msg::SUPPORT_RIGHT:
      return "right";
  }
  return "unknown";
}

nlohmann::ordered_json to_json(const msg::JointCommand& m) {
  return {{"robot_id", m.robot_id()},
          {"cycle", m.cycle()},
          {"sensor_stamp_ns", m.sensor_stamp_ns()},
          {"stamp_ns", m.stamp_ns()},
          {"position_rad", joints_object(m.position_rad())},
          {"stiffness", joints_object(m.stiffness())}};
}

nlohmann::ordered_json to_json(const msg::FootPressure& m) {
  return {{"robot_id", m.robot_id()},
          {"stamp_ns", m.stamp_ns()},
          {"sequence_number", m.sequence_number()},
          {"fsr_kg", array(m.fsr_kg())},
          {"left_total_kg", m.left_total_kg()},
          {"right_total_kg", m.right_total_kg()}};
}

nlohmann::ordered_json to_json(const msg::WalkRequest& m) {
  return {{"robot_id", m.robot_id()},       {"request_id", m.request_id()},
          {"start_cycle", m.start_cycle()}, {"mode", motion_mode_name(m.mode())},
          {"forward_mps", m.forward_mps()}, {"left_mps", m.left_mps()},
          {"turn_rad_s", m.turn_rad_s()},   {"kick_foot", m.kick_foot() == msg::KICK_LEFT ? "left" : "right"},
          {"stamp_ns", m.stamp_ns()}};
}

nlohmann::ordered_json to_json(const msg::StabilityState& m) {
  json terms = json::object();
  for (const auto& term : m.terms()) terms[term.name()] = term.value();
  return {{"robot_id", m.robot_id()},
          {"cycle", m.cycle()},
          {"stamp_ns", m.stamp_ns()},
          {"controller", m.controller()},
          {"mode", motion_mode_name(m.mode())},
          {"phase", m.phase()},
          {"support_foot", support_foot_name(m.support_foot())},
          {"step_count", m.step_count()},
          {"torso_roll_error_rad", m.torso_roll_error_rad()},
          {"torso_pitch_error_rad", m.torso_pitch_error_rad()},
          {"forward_mps", m.forward_mps()},
          {"left_mps", m.left_mps()},
          {"turn_rad_s", m.turn_rad_s()},
          {"left_foot_height_m", m.left_foot_height_m()},
          {"right_foot_height_m", m.right_foot_height_m()},
          {"terms", terms},
          {"cycles_behind", m.cycles_behind()},
          {"request_id", m.request_id()},
          {"compute_ms", m.compute_ms()}};
}

nlohmann::ordered_json to_json(const msg::Odometry& m) {
  return {{"robot_id", m.robot_id()},
          {"cycle", m.cycle()},
          {"stamp_ns", m.stamp_ns()},
          {"engine", m.engine()},
          {"x_m", m.x_m()},
          {"y_m", m.y_m()},
          {"theta_rad", m.theta_rad()},
          {"forward_mps", m.forward_mps()},
          {"left_mps", m.left_mps()},
          {"turn_rad_s", m.turn_rad_s()},
          {"fallen", m.fallen()}};
}

nlohmann::ordered_json to_json(const msg::PushCommand& m) {
  return {{"robot_id", m.robot_id()}, {"push_id", m.push_id()},        {"start_cycle", m.start_cycle()},
          {"body", m.body()},         {"force_n", array(m.force_n())}, {"duration_s", m.duration_s()},
          {"stamp_ns", m.stamp_ns()}};
}

}  // namespace naoloop::dds
