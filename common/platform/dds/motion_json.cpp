// JSON views of the motion loop's types (idl/motion.idl).
#include <vector>

#include "platform/dds/json_codec.h"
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

}  // namespace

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

json to_json(const msg::JointCommand& m) {
  return {{"robot_id", m.robot_id()},
          {"cycle", m.cycle()},
          {"sensor_stamp_ns", m.sensor_stamp_ns()},
          {"stamp_ns", m.stamp_ns()},
          {"position_rad", joints_object(m.position_rad())},
          {"stiffness", joints_object(m.stiffness())}};
}

json to_json(const msg::FootPressure& m) {
  return {{"robot_id", m.robot_id()},
          {"stamp_ns", m.stamp_ns()},
          {"sequence_number", m.sequence_number()},
          {"fsr_kg", array(m.fsr_kg())},
          {"left_total_kg", m.left_total_kg()},
          {"right_total_kg", m.right_total_kg()}};
}

json to_json(const msg::WalkRequest& m) {
  return {{"robot_id", m.robot_id()},       {"request_id", m.request_id()},
          {"start_cycle", m.start_cycle()}, {"mode", motion_mode_name(m.mode())},
          {"forward_mps", m.forward_mps()}, {"left_mps", m.left_mps()},
          {"turn_rad_s", m.turn_rad_s()},   {"kick_foot", m.kick_foot() == msg::KICK_LEFT ? "left" : "right"},
          {"stamp_ns", m.stamp_ns()}};
}

json to_json(const msg::StabilityState& m) {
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

json to_json(const msg::PushCommand& m) {
  return {{"robot_id", m.robot_id()}, {"push_id", m.push_id()},        {"start_cycle", m.start_cycle()},
          {"body", m.body()},         {"force_n", array(m.force_n())}, {"duration_s", m.duration_s()},
          {"stamp_ns", m.stamp_ns()}};
}

}  // namespace naoloop::dds
