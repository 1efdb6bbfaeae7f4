// The LoLA frames against MessagePack written by hand (hand_msgpack.h): every key, its size, the
// key order, the joint order, the accelerometer sign; and malformed frames naming their key.
#include <gtest/gtest.h>

#include "lola_test_frames.h"
#include "robot_io/lola/codec.h"

namespace naoloop::lola {
namespace {

using test::HandMsgpack;
using test::ramp;

TEST(LolaCodec, DecodesEveryKeyOfTheRobotsFrameInTheProjectsOrderAndUnits) {
  const SensorFrame f = decode_sensor_frame(test::robot_sensor_frame().bytes());
  EXPECT_EQ(f.robot_config.body_id, "P0000074A07S94700017");
  EXPECT_EQ(f.robot_config.body_version, "6.0.0");
  EXPECT_EQ(f.robot_config.head_id, "P0000073A07S92900126");
  EXPECT_EQ(f.robot_config.head_version, "6.0.0");
  // LoLA sends the negated specific force: 9.81 down on z reads +9.81 here.
  EXPECT_FLOAT_EQ(f.accel_m_s2[0], -0.25f);
  EXPECT_FLOAT_EQ(f.accel_m_s2[1], 0.5f);
  EXPECT_FLOAT_EQ(f.accel_m_s2[2], 9.75f);
  EXPECT_FLOAT_EQ(f.angles_rad[0], 0.03125f);
  EXPECT_FLOAT_EQ(f.angles_rad[1], -0.0625f);
  EXPECT_FLOAT_EQ(f.battery.charge_fraction, 0.75f);  // [charge, status, current, temperature]
  EXPECT_FLOAT_EQ(f.battery.status, 3.0f);
  EXPECT_FLOAT_EQ(f.battery.current_a, -1.5f);
  EXPECT_FLOAT_EQ(f.battery.temperature_c, 31.0f);
  for (std::size_t k = 0; k < kNumJoints; ++k) {  // LoLA slot k -> the wire joint of its name
    const std::size_t w = *robot::joint_index(kLolaJointNames[k]);
    EXPECT_FLOAT_EQ(f.current_a[w], 1.0f + 0.25f * k);
    EXPECT_FLOAT_EQ(f.position_rad[w], -2.0f + 0.125f * k);
    EXPECT_FLOAT_EQ(f.stiffness[w], 0.03125f * k);
    EXPECT_FLOAT_EQ(f.temperature_c[w], 30.0f + 0.5f * k);
    EXPECT_FLOAT_EQ(f.status[w], static_cast<float>(k % 3));
  }
  for (std::size_t i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(f.fsr_kg[i], 0.5f + 0.25f * i);
  EXPECT_FLOAT_EQ(f.gyro_rad_s[0], 0.125f);
  EXPECT_FLOAT_EQ(f.gyro_rad_s[2], -0.375f);
  EXPECT_FLOAT_EQ(f.sonar_m[0], 1.25f);
  EXPECT_FLOAT_EQ(f.sonar_m[1], 2.5f);
  for (std::size_t i = 0; i < 14; ++i) EXPECT_FLOAT_EQ(f.touch[i], i == 0 || i == 13 ? 1.0f : 0.0f);
}

TEST(LolaCodec, EncodesTheSensorFrameByteForByteAsTheRobotSendsIt) {
  const auto expected = test::robot_sensor_frame().bytes();
  const auto decoded = decode_sensor_frame(expected);
  EXPECT_EQ(encode_sensor_frame(decoded), expected);
  // The first bytes written out: a map of 13, then "RobotConfig" (fixstr 11) with 4 strings.
  ASSERT_GT(expected.size(), 14u);
  EXPECT_EQ(expected[0], 0x8d);
  EXPECT_EQ(expected[1], 0xab);
  EXPECT_EQ(std::string(expected.begin() + 2, expected.begin() + 13), "RobotConfig");
  EXPECT_EQ(expected[13], 0x94);
}

TEST(LolaCodec, EncodesTheAnswerByteForByteWithEveryKeyInOrder) {
  ActuatorFrame a;
  std::array<double, kNumJoints> lola_position{}, lola_stiffness{};
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    lola_position[k] = -1.5 + 0.125 * k;
    lola_stiffness[k] = 0.03125 * k;
  }
  a.position_rad = lola_to_wire(lola_position);
  a.stiffness = lola_to_wire(lola_stiffness);
  a.chest = {1.0, 0.5, 0.0};
  for (std::size_t i = 0; i < 10; ++i) a.l_ear[i] = 0.125 * i, a.r_ear[i] = 1.0 - 0.125 * i;
  for (std::size_t i = 0; i < 24; ++i) a.l_eye[i] = i < 8 ? 1.0 : 0.0, a.r_eye[i] = i >= 16 ? 1.0 : 0.0;
  a.l_foot = {0.0, 1.0, 0.0};
  a.r_foot = {0.0, 0.0, 1.0};
  for (std::size_t i = 0; i < 12; ++i) a.skull[i] = 0.25 * (i % 4);
  a.sonar = {true, false};
  HandMsgpack h;
  h.map(11);
  h.str("Chest").floats({1.0f, 0.5f, 0.0f});
  h.str("LEar").floats(ramp(10, 0.0f, 0.125f));
  std::vector<float> l_eye(24, 0.0f), r_eye(24, 0.0f), skull(12);
  for (int i = 0; i < 8; ++i) l_eye[i] = 1.0f, r_eye[16 + i] = 1.0f;
  for (int i = 0; i < 12; ++i) skull[i] = 0.25f * (i % 4);
  h.str("LEye").floats(l_eye);
  h.str("LFoot").floats({0.0f, 1.0f, 0.0f});
  h.str("Position").floats(ramp(25, -1.5f, 0.125f));
  h.str("REar").floats(ramp(10, 1.0f, -0.125f));
  h.str("REye").floats(r_eye);
  h.str("RFoot").floats({0.0f, 0.0f, 1.0f});
  h.str("Skull").floats(skull);
  h.str("Sonar").array(2).boolean(true).boolean(false);
  h.str("Stiffness").floats(ramp(25, 0.0f, 0.03125f));
  EXPECT_EQ(encode_actuator_frame(a), h.bytes());
  const ActuatorFrame back = decode_actuator_frame(h.bytes());
  EXPECT_EQ(back.position_rad, a.position_rad);
  EXPECT_EQ(back.stiffness, a.stiffness);
  EXPECT_EQ(back.sonar, a.sonar);
  EXPECT_EQ(back.l_eye, a.l_eye);
}

TEST(LolaCodec, AcceptsIntegersAndDoublesWhereTheRobotSendsFloats) {
  auto h = test::robot_sensor_frame([](const std::string& key, HandMsgpack& out) {
    if (key != "Sonar") return false;
    out.array(2).uint(2).f64(0.5);
    return true;
  });
  const SensorFrame f = decode_sensor_frame(h.bytes());
  EXPECT_EQ(f.sonar_m[0], 2.0);
  EXPECT_EQ(f.sonar_m[1], 0.5);
}

void expect_error(const HandMsgpack& frame, const std::string& key, const std::string& words) {
  try {
    decode_sensor_frame(frame.bytes());
    ADD_FAILURE() << "no error for " << key;
  } catch (const FrameError& e) {
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(LolaCodec, AMissingKeyIsNamed) {
  expect_error(
      test::robot_sensor_frame([](const std::string& key, HandMsgpack&) { return key == "FSR"; }, true),
      "FSR", "missing");
}

TEST(LolaCodec, AWrongSizeIsNamedWithBothCounts) {
  expect_error(test::robot_sensor_frame([](const std::string& key, HandMsgpack& out) {
                 if (key != "Gyroscope") return false;
                 out.floats({0.0f, 0.0f});
                 return true;
               }),
               "Gyroscope", "has 2 values, expected 3");
}

TEST(LolaCodec, AWrongTypeIsNamedWithTheIndex) {
  expect_error(test::robot_sensor_frame([](const std::string& key, HandMsgpack& out) {
                 if (key != "Position") return false;
                 auto values = ramp(25, 0.0f);
                 out.array(25);
                 for (int k = 0; k < 25; ++k) k == 4 ? (void)out.str("x") : (void)out.f32(values[k]);
                 return true;
               }),
               "Position", "value 4 is a string");
  expect_error(test::robot_sensor_frame([](const std::string& key, HandMsgpack& out) {
                 if (key != "Battery") return false;
                 out.f32(1.0f);
                 return true;
               }),
               "Battery", "not an array");
  expect_error(test::robot_sensor_frame([](const std::string& key, HandMsgpack& out) {
                 if (key != "RobotConfig") return false;
                 out.floats({1, 2, 3, 4});
                 return true;
               }),
               "RobotConfig", "not a string");
}

TEST(LolaCodec, AFrameThatIsNotOneWholeMapIsRefused) {
  HandMsgpack array;
  array.floats({1.0f});
  EXPECT_THROW(decode_sensor_frame(array.bytes()), FrameError);
  auto bytes = test::robot_sensor_frame().bytes();
  const std::vector<std::uint8_t> truncated(bytes.begin(), bytes.end() - 3);
  try {
    decode_sensor_frame(truncated);
    ADD_FAILURE();
  } catch (const FrameError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  bytes.push_back(0xc0);
  EXPECT_THROW(decode_sensor_frame(bytes), FrameError);
  const std::vector<std::uint8_t> huge = {0xdd, 0xff, 0xff, 0xff, 0xff};  // array 32 of 4 billion
  EXPECT_THROW(decode_sensor_frame(huge), FrameError);
}

}  // namespace
}  // namespace naoloop::lola
