// The JSON views of every wire type (`naoloop echo`, `naoloop bag` exports, the station's session
// files) stay byte-identical: one filled sample of each type, through to_json and through the raw
// (CDR) path, against testdata/json_views.golden. NAOLOOP_WRITE_GOLDEN=1 rewrites the file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "platform/dds/json_codec.h"
#include "platform/dds/messages.h"
#include "platform/dds/raw_topics.h"
#include "platform/recording/cdr_decode.h"

namespace naoloop::dds {
namespace {

template <typename Array>
void ramp(Array& a, double start, double step) {
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = start + step * static_cast<double>(i);
}

msg::MarkerDetection detection() {
  msg::MarkerDetection m;
  m.robot_id("nao-7");
  m.camera(msg::CAMERA_BOTTOM);
  m.image_stamp_ns(123456789012345ull);
  m.image_sequence_number(42);
  m.width_px(640);
  m.height_px(480);
  m.found(true);
  m.quality(0.875);
  std::vector<msg::MarkerCorner> corners(2);
  corners[0].id(3);
  corners[0].u_px(312.25);
  corners[0].v_px(201.5);
  corners[1].id(4);
  corners[1].u_px(1.0 / 3.0);
  corners[1].v_px(-0.1);
  m.corners(corners);
  return m;
}

msg::CalibrationPose pose() {
  msg::CalibrationPose p;
  p.torso_roll_rad(0.01);
  p.torso_pitch_rad(-0.02);
  p.torso_yaw_rad(0.3);
  p.head_yaw_rad(-0.4);
  p.head_pitch_rad(0.25);
  p.camera(msg::CAMERA_TOP);
  return p;
}

msg::FieldPose field_pose(double x) {
  msg::FieldPose p;
  p.x_m(x);
  p.y_m(-x / 2);
  p.theta_rad(0.5);
  return p;
}

msg::CalibrationSample calibration_sample() {
  msg::CalibrationSample m;
  m.robot_id("nao-7");
  m.session_id("20260101-s1");
  m.station_id("station-a");
  m.sample_index(4);
  m.stamp_ns(32);
  m.pose(pose());
  auto a = m.joint_position_rad();
  ramp(a, 0.1, -0.03);
  m.joint_position_rad(a);
  m.torso_roll_rad(0.001);
  m.torso_pitch_rad(0.002);
  m.detection(detection());
  m.approach_sign(-1);
  return m;
}

template <typename Message>
void add(std::ostringstream& out, const char* type, const Message& m) {
  out << type << " " << to_json(m).dump() << "\n";
  const auto bytes = recording::encode_cdr(m);
  out << type << " raw "
      << raw_to_json(std::string("naoloop::msg::") + type, bytes.data(), bytes.size()).dump() << "\n";
}

std::string all_views() {
  std::ostringstream out;
  {
    msg::JointState m;
    m.robot_id("nao-7");
    m.stamp_ns(1000000001ull);
    m.sequence_number(17);
    auto a = m.position_rad();
    ramp(a, -1.0, 0.1);
    m.position_rad(a);
    ramp(a, 0.5, -0.01);
    m.raw_position_rad(a);
    ramp(a, 0.25, 0.02);
    m.commanded_rad(a);
    auto current = m.current_a();
    ramp(current, 0.1, 0.05);
    m.current_a(current);
    auto temperature = m.temperature_c();
    ramp(temperature, 30.0, 1.5);
    m.temperature_c(temperature);
    ramp(a, 1.0, 0.0);
    m.stiffness(a);
    m.offsets_version(3);
    m.offsets_station_id("station-a");
    m.offsets_stamp_ns(99);
    m.moving(true);
    add(out, "JointState", m);
  }
  {
    msg::InertialState m;
    m.robot_id("nao-7");
    m.stamp_ns(5);
    m.sequence_number(6);
    m.torso_roll_rad(0.125);
    m.torso_pitch_rad(-0.0625);
    m.raw_torso_roll_rad(0.2);
    m.raw_torso_pitch_rad(-0.3);
    m.offsets_version(2);
    auto g = m.gyro_rad_s();
    ramp(g, 0.01, 0.02);
    m.gyro_rad_s(g);
    auto acc = m.accel_m_s2();
    ramp(acc, 0.0, 4.9);
    m.accel_m_s2(acc);
    add(out, "InertialState", m);
  }
  {
    msg::CameraImage m;
    m.robot_id("nao-7");
    m.camera(msg::CAMERA_BOTTOM);
    m.stamp_ns(77);
    m.sequence_number(8);
    m.width_px(4);
    m.height_px(2);
    m.format(msg::PIXEL_YUV422);
    m.data(std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
    add(out, "CameraImage", m);
    out << "CameraImage with_data " << to_json(m, true).dump() << "\n";
  }
  add(out, "MarkerDetection", detection());
  {
    msg::CalibrationCommand m;
    m.robot_id("nao-7");
    m.session_id("20260101-s1");
    m.station_id("station-a");
    m.command_id(12);
    m.action(msg::ACTION_CAPTURE);
    m.pose(pose());
    auto a = m.joint_target_rad();
    ramp(a, 0.0, 0.03);
    m.joint_target_rad(a);
    auto approach = m.joint_approach_rad();
    approach[1] = 0.035;  // HeadPitch from 2 deg below
    m.joint_approach_rad(approach);
    m.apply_offsets(true);
    m.stamp_ns(31);
    add(out, "CalibrationCommand", m);
  }
  add(out, "CalibrationSample", calibration_sample());
  {
    msg::CalibrationStatus m;
    m.robot_id("nao-7");
    m.session_id("20260101-s1");
    m.source("robot");
    m.state(msg::STATE_SETTLING);
    m.command_id(12);
    m.samples_done(3);
    m.samples_total(20);
    m.message("settling \"quoted\" \xc3\xa9");
    m.stamp_ns(33);
    add(out, "CalibrationStatus", m);
  }
  {
    msg::CalibrationOffsets m;
    m.robot_id("nao-7");
    m.version(9);
    m.session_id("20260101-s1");
    m.station_id("station-a");
    m.stamp_ns(34);
    auto a = m.joint_offset_rad();
    ramp(a, -0.01, 0.001);
    m.joint_offset_rad(a);
    ramp(a, 0.0001, 0.0001);
    m.joint_stddev_rad(a);
    auto c = m.camera_top_rpy_rad();
    ramp(c, 0.01, 0.01);
    m.camera_top_rpy_rad(c);
    ramp(c, -0.01, 0.02);
    m.camera_bottom_rpy_rad(c);
    ramp(c, 0.001, 0.0);
    m.camera_top_stddev_rad(c);
    m.camera_bottom_stddev_rad(c);
    auto i = m.inertial_offset_rad();
    ramp(i, 0.003, -0.001);
    m.inertial_offset_rad(i);
    m.inertial_stddev_rad(i);
    std::vector<msg::ParameterEstimate> params(1);
    params[0].name("LHipRoll");
    params[0].value_rad(0.0261799);
    params[0].stddev_rad(1e-4);
    m.parameters(params);
    m.rms_reprojection_px(0.61);
    m.max_reprojection_px(2.5);
    m.samples(24);
    m.accepted(true);
    m.verdict("accepted: rms 0.61 px");
    add(out, "CalibrationOffsets", m);
  }
  {
    msg::JointCommand m;
    m.robot_id("nao-7");
    m.cycle(1001);
    m.sensor_stamp_ns(40);
    m.stamp_ns(41);
    auto a = m.position_rad();
    ramp(a, 0.2, -0.02);
    m.position_rad(a);
    ramp(a, 0.9, 0.0);
    m.stiffness(a);
    add(out, "JointCommand", m);
  }
  {
    msg::FootPressure m;
    m.robot_id("nao-7");
    m.stamp_ns(42);
    m.sequence_number(43);
    auto f = m.fsr_kg();
    ramp(f, 0.5, 0.25);
    m.fsr_kg(f);
    m.left_total_kg(2.5);
    m.right_total_kg(2.75);
    add(out, "FootPressure", m);
  }
  {
    msg::WalkRequest m;
    m.robot_id("nao-7");
    m.request_id(5);
    m.start_cycle(1200);
    m.mode(msg::MOTION_WALK);
    m.forward_mps(0.15);
    m.left_mps(-0.05);
    m.turn_rad_s(0.2);
    m.kick_foot(msg::KICK_LEFT);
    m.stamp_ns(44);
    add(out, "WalkRequest", m);
  }
  {
    msg::StabilityState m;
    m.robot_id("nao-7");
    m.cycle(1300);
    m.stamp_ns(45);
    m.controller("capture_point");
    m.mode(msg::MOTION_KICK);
    m.phase(0.375);
    m.support_foot(msg::SUPPORT_LEFT);
    m.step_count(11);
    m.torso_roll_error_rad(0.004);
    m.torso_pitch_error_rad(-0.006);
    m.forward_mps(0.1);
    m.left_mps(0.0);
    m.turn_rad_s(-0.1);
    m.left_foot_height_m(0.02);
    m.right_foot_height_m(0.0);
    std::vector<msg::ControllerTerm> terms(2);
    terms[0].name("ankle_pitch");
    terms[0].value(0.01);
    terms[1].name("hip_roll");
    terms[1].value(-0.02);
    m.terms(terms);
    m.cycles_behind(1);
    m.request_id(5);
    m.compute_ms(0.42);
    add(out, "StabilityState", m);
  }
  {
    msg::TeamState m;
    m.robot_id("nao-7");
    m.stamp_ns(50);
    m.cycle(51);
    m.team_number(19);
    m.player(3);
    m.pose(field_pose(1.5));
    m.pose_std_m(0.2);
    m.ball_seen(true);
    m.ball_x_m(2.0);
    m.ball_y_m(-1.0);
    m.ball_age_s(0.3);
    m.fallen(false);
    m.penalised(true);
    m.intention(msg::TEAM_ROLE_LEADER);
    m.assignment_hash(0xdeadbeef);
    m.messages_sent(10);
    m.messages_received(20);
    m.messages_dropped(2);
    m.gc_packets_received(30);
    m.gc_packets_dropped(1);
    m.sends_held_by_budget(4);
    m.pose_from_localization(true);
    add(out, "TeamState", m);
  }
  {
    msg::TeamDecision m;
    m.robot_id("nao-7");
    m.stamp_ns(52);
    m.cycle(53);
    m.player(3);
    m.method(msg::TEAM_METHOD_AUCTION);
    auto roles = m.role_of_player();
    for (std::size_t p = 0; p < roles.size(); ++p) roles[p] = static_cast<msg::TeamRole>(p % 9);
    m.role_of_player(roles);
    auto targets = m.target_of_player();
    for (std::size_t p = 0; p < targets.size(); ++p) targets[p] = field_pose(0.5 * static_cast<double>(p));
    m.target_of_player(targets);
    auto tasks = m.task_of_player();
    for (std::size_t p = 0; p < tasks.size(); ++p) tasks[p] = static_cast<std::int16_t>(p * 2);
    m.task_of_player(tasks);
    m.hash(77);
    m.teammates_heard(4);
    add(out, "TeamDecision", m);
  }
  {
    msg::TeamPerception m;
    m.robot_id("nao-7");
    m.cycle(54);
    m.time_s(12.5);
    m.pose(field_pose(-2.0));
    m.pose_std_m(0.1);
    m.ball_seen(true);
    m.ball_x_m(0.5);
    m.ball_y_m(0.25);
    m.ball_age_s(0.0);
    m.fallen(true);
    add(out, "TeamPerception", m);
  }
  {
    msg::GameControl m;
    m.robot_id("nao-7");
    m.stamp_ns(55);
    m.packet_number(56);
    m.state(msg::TEAM_GAME_PLAYING);
    m.set_play(2);
    m.first_half(true);
    m.kicking_team(19);
    m.our_kickoff(true);
    m.secs_remaining(300);
    m.secondary_time(10);
    m.team_number(19);
    m.opponent_team_number(5);
    m.message_budget(1200);
    auto pen = m.penalty_of_player();
    for (std::size_t p = 0; p < pen.size(); ++p) pen[p] = static_cast<std::uint8_t>(p % 3);
    m.penalty_of_player(pen);
    m.packets_received(57);
    m.packets_dropped(58);
    add(out, "GameControl", m);
  }
  {
    msg::PushCommand m;
    m.robot_id("nao-7");
    m.push_id(6);
    m.start_cycle(1400);
    m.body("torso");
    auto f = m.force_n();
    ramp(f, 10.0, -5.0);
    m.force_n(f);
    m.duration_s(0.1);
    m.stamp_ns(59);
    add(out, "PushCommand", m);
  }
  {
    msg::RobotPose m;
    m.robot_id("nao-7");
    m.stamp_ns(60);
    m.pose(field_pose(1.25));
    auto c = m.covariance();
    ramp(c, 0.01, 0.001);
    m.covariance(c);
    m.quality(0.75);
    m.particle_count(400);
    add(out, "RobotPose", m);
  }
  {
    msg::FieldFeatures m;
    m.robot_id("nao-7");
    m.camera(msg::CAMERA_BOTTOM);
    m.stamp_ns(61);
    m.image_sequence_number(62);
    auto persistent = m.persistent_variance_rad2();
    ramp(persistent, 1e-6, 1e-6);
    m.persistent_variance_rad2(persistent);
    auto white = m.white_variance_rad2();
    ramp(white, 2e-5, 0.0);
    m.white_variance_rad2(white);
    for (int k = 0; k < 2; ++k) {
      msg::FieldFeature f;
      f.type(k == 0 ? msg::FEATURE_T_JUNCTION : msg::FEATURE_BALL);
      f.x_m(1.5 + k);
      f.y_m(k == 0 ? 0.0 : -0.25);
      auto c = f.covariance_m2();
      ramp(c, 0.001, 0.0005);
      f.covariance_m2(c);
      f.own_covariance_m2({0.0001, 0.0, 0.0, 0.0002});
      auto j = f.shared_jacobian();
      ramp(j, -0.5, 0.0625);
      f.shared_jacobian(j);
      f.orientation_rad(k == 0 ? 0.5 : 0.0);
      f.orientation_stddev_rad(k == 0 ? 0.05 : 0.0);
      f.u_px(320.5f + k);
      f.v_px(240.25f);
      m.features().push_back(f);
    }
    add(out, "FieldFeatures", m);
  }
  {
    msg::Odometry m;
    m.robot_id("nao-7");
    m.cycle(63);
    m.stamp_ns(64);
    m.engine("preview");
    m.x_m(0.75);
    m.y_m(-0.125);
    m.theta_rad(0.25);
    m.forward_mps(0.3);
    m.left_mps(0.05);
    m.turn_rad_s(-0.5);
    m.fallen(true);
    add(out, "Odometry", m);
  }
  {
    msg::BallEstimate m;
    m.robot_id("nao-7");
    m.stamp_ns(65);
    m.known(true);
    m.x_m(1.5);
    m.y_m(-0.75);
    m.vx_mps(0.5);
    m.vy_mps(-0.25);
    m.covariance_m2({0.01, 0.002, 0.002, 0.02});
    m.age_s(0.125);
    m.sightings(12);
    add(out, "BallEstimate", m);
  }
  return out.str();
}

TEST(JsonViews, EveryWireTypeIsShownAsBefore) {
  const std::string golden_path =
      std::string(NAOLOOP_SOURCE_DIR) + "/tests/platform/dds/testdata/json_views.golden";
  const std::string views = all_views();
  if (std::getenv("NAOLOOP_WRITE_GOLDEN") != nullptr) std::ofstream(golden_path) << views;
  std::ifstream in(golden_path);
  ASSERT_TRUE(in) << golden_path;
  std::stringstream golden;
  golden << in.rdbuf();
  EXPECT_EQ(views, golden.str());
}

// The station's session files: the view read back is the sample; files older than station_id and
// approach_sign (the first sessions' format) are still read.
TEST(JsonViews, ACalibrationSampleReadsBackFromItsViewAndFromTheOlderFormat) {
  const msg::CalibrationSample m = calibration_sample();
  const nlohmann::json view = nlohmann::json::parse(to_json(m).dump());
  EXPECT_EQ(calibration_sample_from_json(view, "0004.json"), m);
  nlohmann::json old = view;
  old.erase("station_id");
  old.erase("approach_sign");
  const msg::CalibrationSample read = calibration_sample_from_json(old, "0004.json");
  EXPECT_EQ(read.station_id(), "");
  EXPECT_EQ(read.approach_sign(), 0);
  EXPECT_EQ(read.joint_position_rad(), m.joint_position_rad());
  EXPECT_EQ(read.detection(), m.detection());
  nlohmann::json bad = view;
  bad["sample_index"] = -1;
  EXPECT_ANY_THROW(calibration_sample_from_json(bad, "0004.json"));
}

// The list's names are the generated types' registered names, and every topic's type is on it.
TEST(WireTypes, EveryListedNameIsTheRegisteredNameAndEveryTopicHasARawType) {
  int listed = 0;
#define CHECK_WIRE_TYPE(Type)                                                       \
  EXPECT_EQ(WireType<msg::Type>::name, msg::Type##PubSubType().getName()) << #Type; \
  EXPECT_TRUE(has_raw_type(WireType<msg::Type>::name)) << #Type;                    \
  ++listed;
  NAOLOOP_WIRE_TYPES(CHECK_WIRE_TYPE)
#undef CHECK_WIRE_TYPE
  EXPECT_EQ(listed, kNumWireTypes);
  for (const TopicSpec& t : topics::kAll) EXPECT_TRUE(has_raw_type(t.type_name)) << t.name;
  static_assert(std::is_same_v<decltype(topics::kCalibrationResult)::message_type, msg::CalibrationOffsets>);
}

TEST(WireTypes, ATopicFoundAtRunTimeIsCheckedAgainstItsType) {
  EXPECT_EQ(Topic<msg::JointState>::checked(*find_topic("joint_state")).name, topics::kJointState.name);
  EXPECT_THROW(Topic<msg::JointState>::checked(*find_topic("inertial_state")), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::dds
