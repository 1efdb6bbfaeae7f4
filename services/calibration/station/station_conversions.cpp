#include "calibration/station/station_conversions.h"

#include <chrono>
#include <cmath>

#include "platform/robot/nao_joints.h"

namespace naoloop::station {
namespace {

using calibration::Param;

// The wire joint each joint parameter corrects.
constexpr std::pair<Param, robot::Joint> kJointParams[] = {
    {calibration::kHipYawPitch, robot::Joint::kLHipYawPitch},
    {calibration::kLHipRoll, robot::Joint::kLHipRoll},
    {calibration::kLHipPitch, robot::Joint::kLHipPitch},
    {calibration::kLKneePitch, robot::Joint::kLKneePitch},
    {calibration::kLAnklePitch, robot::Joint::kLAnklePitch},
    {calibration::kLAnkleRoll, robot::Joint::kLAnkleRoll},
    {calibration::kRHipRoll, robot::Joint::kRHipRoll},
    {calibration::kRHipPitch, robot::Joint::kRHipPitch},
    {calibration::kRKneePitch, robot::Joint::kRKneePitch},
    {calibration::kRAnklePitch, robot::Joint::kRAnklePitch},
    {calibration::kRAnkleRoll, robot::Joint::kRAnkleRoll},
    {calibration::kHeadYaw, robot::Joint::kHeadYaw},
    {calibration::kHeadPitch, robot::Joint::kHeadPitch},
};

double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

offsets::RobotOffsets to_robot_offsets(const calibration::CalibrationResult& r, const std::string& session_id,
                                       const std::string& station_id, std::uint32_t samples) {
  offsets::RobotOffsets o;
  o.robot_id = r.robot_id;
  o.session_id = session_id;
  o.station_id = station_id;
  o.stamp_ns = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                              std::chrono::system_clock::now().time_since_epoch())
                                              .count());
  for (const auto& [param, joint] : kJointParams) {
    o.joint_offset_rad[robot::index(joint)] = r.estimate_rad[param];
    o.joint_stddev_rad[robot::index(joint)] = finite_or_zero(r.std_rad[param]);
  }
  for (int k = 0; k < 3; ++k) {
    o.camera_top_rpy_rad[k] = r.estimate_rad[calibration::kTopCameraX + k];
    o.camera_bottom_rpy_rad[k] = r.estimate_rad[calibration::kBottomCameraX + k];
    o.camera_top_stddev_rad[k] = finite_or_zero(r.std_rad[calibration::kTopCameraX + k]);
    o.camera_bottom_stddev_rad[k] = finite_or_zero(r.std_rad[calibration::kBottomCameraX + k]);
  }
  for (int k = 0; k < 2; ++k) {
    o.inertial_offset_rad[k] = -r.estimate_rad[calibration::kImuRoll + k];
    o.inertial_stddev_rad[k] = finite_or_zero(r.std_rad[calibration::kImuRoll + k]);
  }
  for (int p = 0; p < calibration::kNumParams; ++p) {
    if (!r.enabled[p]) continue;
    o.parameters.push_back({calibration::kParamNames[p], r.estimate_rad[p], finite_or_zero(r.std_rad[p])});
  }
  if (r.backlash.estimated) {
    for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
      if (!r.backlash.observable[k]) continue;
      o.parameters.push_back({calibration::backlash_param_name(k), r.backlash.value_rad[k],
                              finite_or_zero(r.backlash.std_rad[k])});
    }
  }
  o.rms_reprojection_px = finite_or_zero(r.rms_px);
  o.max_reprojection_px = finite_or_zero(r.max_px);
  o.samples = samples;
  o.accepted = r.verdict.accepted;
  if (r.verdict.accepted) {
    o.verdict = "accepted";
  } else {
    for (const auto& reason : r.verdict.reasons) o.verdict += (o.verdict.empty() ? "" : "; ") + reason;
    if (o.verdict.empty()) o.verdict = "rejected";
  }
  return o;
}

calibration::ParamVector to_param_vector(const offsets::RobotOffsets& o) {
  calibration::ParamVector p{};
  for (const auto& [param, joint] : kJointParams) p[param] = o.joint_offset_rad[robot::index(joint)];
  for (int k = 0; k < 3; ++k) {
    p[calibration::kTopCameraX + k] = o.camera_top_rpy_rad[k];
    p[calibration::kBottomCameraX + k] = o.camera_bottom_rpy_rad[k];
  }
  for (int k = 0; k < 2; ++k) p[calibration::kImuRoll + k] = -o.inertial_offset_rad[k];
  for (const auto& named : o.parameters) {
    if (const auto index = calibration::param_from_name(named.name)) p[*index] = named.value_rad;
  }
  return p;
}

}  // namespace naoloop::station
