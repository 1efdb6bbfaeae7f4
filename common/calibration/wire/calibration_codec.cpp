#include "calibration/wire/calibration_codec.h"

#include <limits>
#include <stdexcept>
#include <string>

#include "platform/robot/nao_joints.h"

namespace naoloop::wire {
namespace {

// A 32-bit unsigned wire field as the solver's int: refused above INT_MAX, where a cast turns it negative.
int as_int(std::uint32_t value, std::uint32_t sample_index, const std::string& field) {
  constexpr auto kMax = static_cast<std::uint32_t>(std::numeric_limits<int>::max());
  if (value > kMax) {
    throw std::invalid_argument("sample " + std::to_string(sample_index) + ": " + field +
                                " must be at most " + std::to_string(kMax) + ", got " +
                                std::to_string(value));
  }
  return static_cast<int>(value);
}

}  // namespace

msg::CalibrationOffsets to_message(const offsets::RobotOffsets& o) {
  offsets::validate(o);
  msg::CalibrationOffsets m;
  m.robot_id(o.robot_id);
  m.version(o.version);
  m.session_id(o.session_id);
  m.station_id(o.station_id);
  m.stamp_ns(o.stamp_ns);
  m.joint_offset_rad(o.joint_offset_rad);
  m.joint_stddev_rad(o.joint_stddev_rad);
  m.camera_top_rpy_rad(o.camera_top_rpy_rad);
  m.camera_bottom_rpy_rad(o.camera_bottom_rpy_rad);
  m.camera_top_stddev_rad(o.camera_top_stddev_rad);
  m.camera_bottom_stddev_rad(o.camera_bottom_stddev_rad);
  m.inertial_offset_rad(o.inertial_offset_rad);
  m.inertial_stddev_rad(o.inertial_stddev_rad);
  std::vector<msg::ParameterEstimate> params;
  for (const auto& p : o.parameters) {
    msg::ParameterEstimate e;
    e.name(p.name);
    e.value_rad(p.value_rad);
    e.stddev_rad(p.stddev_rad);
    params.push_back(e);
  }
  m.parameters(params);
  m.rms_reprojection_px(o.rms_reprojection_px);
  m.max_reprojection_px(o.max_reprojection_px);
  m.samples(o.samples);
  m.accepted(o.accepted);
  m.verdict(o.verdict);
  return m;
}

offsets::RobotOffsets from_message(const msg::CalibrationOffsets& m) {
  offsets::RobotOffsets o;
  o.robot_id = m.robot_id();
  o.version = m.version();
  o.session_id = m.session_id();
  o.station_id = m.station_id();
  o.stamp_ns = m.stamp_ns();
  o.joint_offset_rad = m.joint_offset_rad();
  o.joint_stddev_rad = m.joint_stddev_rad();
  o.camera_top_rpy_rad = m.camera_top_rpy_rad();
  o.camera_bottom_rpy_rad = m.camera_bottom_rpy_rad();
  o.camera_top_stddev_rad = m.camera_top_stddev_rad();
  o.camera_bottom_stddev_rad = m.camera_bottom_stddev_rad();
  o.inertial_offset_rad = m.inertial_offset_rad();
  o.inertial_stddev_rad = m.inertial_stddev_rad();
  for (const auto& p : m.parameters()) o.parameters.push_back({p.name(), p.value_rad(), p.stddev_rad()});
  o.rms_reprojection_px = m.rms_reprojection_px();
  o.max_reprojection_px = m.max_reprojection_px();
  o.samples = m.samples();
  o.accepted = m.accepted();
  o.verdict = m.verdict();
  offsets::validate(o);
  return o;
}

calibration::CalibrationSample to_calibration_sample(const msg::CalibrationSample& m) {
  calibration::CalibrationSample s;
  s.id = "s" + std::to_string(m.sample_index());
  s.camera = m.detection().camera() == msg::CAMERA_TOP ? "top" : "bottom";
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    s.joint_angles_rad[std::string(robot::kJointNames[i])] = m.joint_position_rad()[i];
  }
  s.inertial = calibration::InertialAngles{m.torso_roll_rad(), m.torso_pitch_rad()};
  const auto& corners = m.detection().corners();
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const int id =
        as_int(corners[k].id(), m.sample_index(), "detection.corners[" + std::to_string(k) + "].id");
    s.corners.push_back({id, Eigen::Vector2d(corners[k].u_px(), corners[k].v_px())});
  }
  s.image_width_px = as_int(m.detection().width_px(), m.sample_index(), "detection.width_px");
  s.image_height_px = as_int(m.detection().height_px(), m.sample_index(), "detection.height_px");
  s.approach_sign = m.approach_sign();
  return s;
}

}  // namespace naoloop::wire
