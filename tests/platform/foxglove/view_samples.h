// Deterministic samples for the Foxglove tests: robot nao-3's joints, its top camera's YUYV image
// and the marker's corners on it, a team of two (nao-3 player 2 Leader, nao-4 player 1
// GoalKeeper) with nao-3's decision, and a calibration in progress.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "platform/dds/messages.h"

namespace naoloop::test {

inline constexpr std::uint64_t kStamp0_ns = 1'700'000'000'000'000'000ull;

inline msg::JointState view_joint_state(int i) {
  msg::JointState m;
  m.robot_id("nao-3");
  m.stamp_ns(kStamp0_ns + 12'000'000ull * static_cast<unsigned>(i));
  m.sequence_number(static_cast<unsigned>(i));
  for (int k = 0; k < 25; ++k) m.position_rad()[k] = 0.01 * k - 0.1;
  return m;
}

// YUYV; byte p is (p + i) mod 251.
inline msg::CameraImage view_camera_image(int i, unsigned width_px = 64, unsigned height_px = 48) {
  msg::CameraImage m;
  m.robot_id("nao-3");
  m.camera(msg::CAMERA_TOP);
  m.stamp_ns(kStamp0_ns + 33'000'000ull * static_cast<unsigned>(i));
  m.sequence_number(static_cast<unsigned>(i));
  m.width_px(width_px);
  m.height_px(height_px);
  m.format(msg::PIXEL_YUV422);
  std::vector<std::uint8_t> data(std::size_t{width_px} * height_px * 2);
  for (std::size_t p = 0; p < data.size(); ++p) data[p] = static_cast<std::uint8_t>((p + i) % 251);
  m.data(std::move(data));
  return m;
}

inline msg::MarkerDetection view_marker_detection(int i) {
  msg::MarkerDetection m;
  m.robot_id("nao-3");
  m.camera(msg::CAMERA_TOP);
  m.image_stamp_ns(kStamp0_ns + 33'000'000ull * static_cast<unsigned>(i));
  m.image_sequence_number(static_cast<unsigned>(i));
  m.width_px(64);
  m.height_px(48);
  m.found(true);
  m.quality(0.875);
  for (unsigned k = 0; k < 4; ++k) {
    msg::MarkerCorner c;
    c.id(k);
    c.u_px(10.5 + 10 * k);
    c.v_px(20.25 + 5 * k);
    m.corners().push_back(c);
  }
  return m;
}

inline msg::TeamState view_team_state(const std::string& robot, int player, double x_m, double y_m, int i) {
  msg::TeamState m;
  m.robot_id(robot);
  m.stamp_ns(kStamp0_ns + 100'000'000ull * static_cast<unsigned>(i));
  m.team_number(12);
  m.player(static_cast<std::uint8_t>(player));
  m.pose().x_m(x_m);
  m.pose().y_m(y_m);
  m.pose().theta_rad(0.5);
  m.intention(player == 1 ? msg::TEAM_ROLE_GOALKEEPER : msg::TEAM_ROLE_LEADER);
  m.ball_seen(true);
  m.ball_x_m(1.5);
  m.ball_y_m(-0.5);
  return m;
}

inline msg::TeamDecision view_team_decision(int i) {
  msg::TeamDecision m;
  m.robot_id("nao-3");
  m.stamp_ns(kStamp0_ns + 100'000'000ull * static_cast<unsigned>(i));
  m.player(2);
  m.role_of_player()[1] = msg::TEAM_ROLE_GOALKEEPER;
  m.role_of_player()[2] = msg::TEAM_ROLE_LEADER;
  m.target_of_player()[2].x_m(1.25);
  m.target_of_player()[2].y_m(-0.5);
  return m;
}

inline msg::CalibrationStatus view_calibration_status(int i) {
  msg::CalibrationStatus m;
  m.robot_id("nao-3");
  m.session_id("s1");
  m.source("robot");
  m.state(msg::STATE_CAPTURING);
  m.samples_done(3);
  m.samples_total(12);
  m.message("capturing pose 4");
  m.stamp_ns(kStamp0_ns + 500'000'000ull * static_cast<unsigned>(i));
  return m;
}

}  // namespace naoloop::test
