// The native conversion (common/platform/foxglove) and the server's protocol and queue
// (common/platform/foxglove_ws), without a network: what Foxglove will read in each message.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "platform/foxglove/base64.h"
#include "platform/foxglove/channel_names.h"
#include "platform/foxglove/native_converter.h"
#include "platform/foxglove_ws/client_queue.h"
#include "platform/foxglove_ws/protocol.h"
#include "platform/recording/cdr_decode.h"
#include "view_samples.h"

namespace naoloop {
namespace {

using nlohmann::json;

std::map<std::string, json> convert(foxglove::NativeConverter& converter, const std::string& topic,
                                    const std::vector<std::uint8_t>& cdr) {
  std::map<std::string, json> out;
  EXPECT_TRUE(
      converter.convert(topic, cdr.data(), cdr.size(), nullptr, [&](const foxglove::NativeMessage& m) {
        out[m.channel->topic] = json::parse(m.json);
        out[m.channel->topic]["__schema"] = m.channel->schema_name;
      }));
  return out;
}

std::string base64(const std::string& text) {
  std::string out;
  foxglove::append_base64(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), out);
  return out;
}

TEST(FoxgloveNative, Base64MatchesTheRfcVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

TEST(FoxgloveNative, YuyvImageBecomesARawImageWithoutConvertingPixels) {
  foxglove::NativeConverter converter;
  const auto image = test::view_camera_image(1, 8, 2);
  const auto out = convert(converter, "naoloop/camera_image", recording::encode_cdr(image));
  ASSERT_EQ(out.count("foxglove/camera/nao-3/top/image"), 1u);
  const json& m = out.at("foxglove/camera/nao-3/top/image");
  EXPECT_EQ(m["__schema"], "foxglove.RawImage");
  EXPECT_EQ(m["encoding"], "yuyv");
  EXPECT_EQ(m["width"], 8);
  EXPECT_EQ(m["height"], 2);
  EXPECT_EQ(m["step"], 16);
  EXPECT_EQ(m["frame_id"], "nao-3/top_camera");
  EXPECT_EQ(m["timestamp"]["sec"], image.stamp_ns() / 1000000000u);
  EXPECT_EQ(m["timestamp"]["nsec"], image.stamp_ns() % 1000000000u);
  std::string expected;
  foxglove::append_base64(image.data().data(), image.data().size(), expected);
  EXPECT_EQ(m["data"], expected);
}

TEST(FoxgloveNative, ImageWhoseDataDoesNotMatchItsSizeGivesNothing) {
  foxglove::NativeConverter converter;
  auto image = test::view_camera_image(1, 8, 2);
  image.width_px(9);
  EXPECT_TRUE(convert(converter, "naoloop/camera_image", recording::encode_cdr(image)).empty());
}

TEST(FoxgloveNative, DetectionBecomesAnnotationsOnItsImageStamp) {
  foxglove::NativeConverter converter;
  const auto detection = test::view_marker_detection(1);
  const auto out = convert(converter, "naoloop/marker_detection", recording::encode_cdr(detection));
  const json& m = out.at("foxglove/camera/nao-3/top/corners");
  EXPECT_EQ(m["__schema"], "foxglove.ImageAnnotations");
  ASSERT_EQ(m["points"].size(), 1u);
  ASSERT_EQ(m["points"][0]["points"].size(), 4u);
  EXPECT_EQ(m["points"][0]["points"][1]["x"], 20.5);
  EXPECT_EQ(m["points"][0]["points"][1]["y"], 25.25);
  EXPECT_EQ(m["points"][0]["timestamp"]["nsec"], detection.image_stamp_ns() % 1000000000u);
  EXPECT_EQ(m["texts"][0]["text"], "found: 4 corners, quality 0.88");
}

TEST(FoxgloveNative, TeamBecomesOneSceneWithRobotsTargetsBallAndField) {
  foxglove::NativeConverter converter;
  convert(converter, "naoloop/team_state",
          recording::encode_cdr(test::view_team_state("nao-4", 1, -4.0, 0.0, 1)));
  convert(converter, "naoloop/team_decision", recording::encode_cdr(test::view_team_decision(1)));
  const auto out = convert(converter, "naoloop/team_state",
                           recording::encode_cdr(test::view_team_state("nao-3", 2, 0.5, 1.0, 2)));
  const json& scene = out.at("foxglove/field");
  EXPECT_EQ(scene["__schema"], "foxglove.SceneUpdate");
  std::map<std::string, json> entities;
  for (const auto& e : scene["entities"]) entities[e["id"]] = e;
  ASSERT_EQ(entities.size(), 5u);  // field, two robots, nao-3's target, ball
  EXPECT_EQ(entities["robot/nao-3"]["texts"][0]["text"], "nao-3 #2 Leader");
  EXPECT_EQ(entities["robot/nao-4"]["texts"][0]["text"], "nao-4 #1 GoalKeeper");
  EXPECT_EQ(entities["robot/nao-3"]["arrows"][0]["pose"]["position"]["x"], 0.5);
  EXPECT_EQ(entities["target/nao-3"]["spheres"][0]["pose"]["position"]["x"], 1.25);
  EXPECT_EQ(entities["ball"]["spheres"][0]["pose"]["position"]["x"], 1.5);
  EXPECT_EQ(entities["field"]["frame_id"], "field");
  EXPECT_EQ(entities["field"]["lines"].size(), 2u);
}

TEST(FoxgloveNative, CalibrationStatusBecomesProgressAndLog) {
  foxglove::NativeConverter converter;
  const auto out = convert(converter, "naoloop/calibration_status",
                           recording::encode_cdr(test::view_calibration_status(1)));
  EXPECT_EQ(out.at("foxglove/calibration/progress")["progress"], 0.25);
  EXPECT_EQ(out.at("foxglove/calibration/progress")["state"], "capturing");
  EXPECT_EQ(out.at("foxglove/calibration/log")["message"], "capturing pose 4");
}

TEST(FoxgloveNative, UndecodableSampleIsReportedAndGivesNothing) {
  foxglove::NativeConverter converter;
  const std::vector<std::uint8_t> junk = {0, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f};
  int messages = 0;
  EXPECT_FALSE(converter.convert("naoloop/camera_image", junk.data(), junk.size(), nullptr,
                                 [&](const foxglove::NativeMessage&) { ++messages; }));
  EXPECT_EQ(messages, 0);
}

TEST(FoxgloveNative, RobotIdsFromTheWireCannotMakeUnboundedChannels) {
  foxglove::NativeConverter converter;
  std::set<std::string> topics;
  for (int i = 0; i < 300; ++i) {
    auto detection = test::view_marker_detection(1);
    detection.robot_id("robot/" + std::to_string(i) + " ../x");
    const auto cdr = recording::encode_cdr(detection);
    converter.convert("naoloop/marker_detection", cdr.data(), cdr.size(), nullptr,
                      [&](const foxglove::NativeMessage& m) { topics.insert(m.channel->topic); });
  }
  EXPECT_EQ(topics.size(), foxglove::NativeConverter::kMaxChannels);
  EXPECT_EQ(converter.channels_refused(), 300 - foxglove::NativeConverter::kMaxChannels);
  EXPECT_EQ(*topics.begin(), "foxglove/camera/robot_0_.._x/top/corners");
}

TEST(FoxgloveNative, InvalidUtf8FromTheWireStillGivesValidJson) {
  foxglove::NativeConverter converter;
  auto state = test::view_team_state("nao-\xff\xfe", 2, 0.5, 1.0, 1);
  const auto scene = convert(converter, "naoloop/team_state", recording::encode_cdr(state));
  ASSERT_EQ(scene.count("foxglove/field"), 1u);
  auto status = test::view_calibration_status(1);
  status.message("bad \xc3 byte");
  const auto out = convert(converter, "naoloop/calibration_status", recording::encode_cdr(status));
  EXPECT_EQ(out.count("foxglove/calibration/log"), 1u);
}

TEST(FoxgloveNative, UnwatchedChannelIsNotBuilt) {
  foxglove::NativeConverter converter;
  const auto cdr = recording::encode_cdr(test::view_camera_image(1));
  int built = 0;
  converter.convert(
      "naoloop/camera_image", cdr.data(), cdr.size(), [](const foxglove::NativeChannel&) { return false; },
      [&](const foxglove::NativeMessage&) { ++built; });
  EXPECT_EQ(built, 0);
}

TEST(FoxgloveProtocol, SubscribeAndUnsubscribeAreParsed) {
  const auto s = foxglove_ws::parse_client_text(
      R"({"op":"subscribe","subscriptions":[{"id":3,"channelId":7},{"id":4,"channelId":9}]})");
  EXPECT_EQ(s.kind, foxglove_ws::ClientRequest::Kind::kSubscribe);
  ASSERT_EQ(s.subscriptions.size(), 2u);
  EXPECT_EQ(s.subscriptions[1], std::make_pair(4u, 9u));
  const auto u = foxglove_ws::parse_client_text(R"({"op":"unsubscribe","subscriptionIds":[3]})");
  EXPECT_EQ(u.kind, foxglove_ws::ClientRequest::Kind::kUnsubscribe);
  EXPECT_EQ(u.subscription_ids, std::vector<std::uint32_t>{3});
}

foxglove_ws::ProtocolError::Kind error_of(const std::string& text) {
  try {
    foxglove_ws::parse_client_text(text);
  } catch (const foxglove_ws::ProtocolError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "accepted: " << text;
  return foxglove_ws::ProtocolError::Kind::kMalformed;
}

TEST(FoxgloveProtocol, MalformedAndPublishingMessagesAreRefusedWithTheirKind) {
  using Kind = foxglove_ws::ProtocolError::Kind;
  EXPECT_EQ(error_of("{not json"), Kind::kMalformed);
  EXPECT_EQ(error_of("[1,2]"), Kind::kMalformed);
  EXPECT_EQ(error_of(R"({"op":"fly"})"), Kind::kMalformed);
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})"), Kind::kMalformed);
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})"),
            Kind::kMalformed);
  EXPECT_EQ(error_of(R"({"op":"subscribe"})"), Kind::kMalformed);
  EXPECT_EQ(error_of(R"({"op":"advertise","channels":[]})"), Kind::kRefused);
  EXPECT_EQ(error_of(R"({"op":"setParameters","parameters":[]})"), Kind::kRefused);
  const std::uint8_t publish[] = {0x01, 1, 0, 0, 0, 42};
  EXPECT_EQ(foxglove_ws::refuse_client_binary(publish, sizeof publish).kind(), Kind::kRefused);
}

TEST(FoxgloveProtocol, MessageDataHeaderIsLittleEndian) {
  const auto h = foxglove_ws::message_data_header(0x04030201u, 0x0807060504030201ull);
  const std::array<std::uint8_t, 13> expected = {1, 1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(h, expected);
}

TEST(FoxgloveProtocol, StatusIsValidJsonEvenQuotingInvalidUtf8) {
  const json status =
      json::parse(foxglove_ws::status_json(foxglove_ws::StatusLevel::kError, "bad \xff byte"));
  EXPECT_EQ(status["op"], "status");
  EXPECT_EQ(status["level"], 2);
}

foxglove_ws::Payload payload_of(std::size_t bytes, std::uint8_t tag) {
  return std::make_shared<const std::vector<std::uint8_t>>(bytes, tag);
}

TEST(FoxgloveClientQueue, SlowClientLosesItsOldestDataFirstAndCountsThem) {
  foxglove_ws::ClientQueue queue({3, 1 << 20, 10});
  for (std::uint8_t i = 0; i < 5; ++i)
    queue.push_data(foxglove_ws::message_data_header(1, i), payload_of(10, i));
  EXPECT_EQ(queue.dropped(), 2u);
  foxglove_ws::Outgoing out;
  ASSERT_TRUE(queue.pop(out));
  EXPECT_EQ((*out.payload)[0], 2);  // 0 and 1 were dropped
}

TEST(FoxgloveClientQueue, BytesBoundDropsOldestAndControlIsNeverDropped) {
  foxglove_ws::ClientQueue queue({100, 1000, 2});
  ASSERT_TRUE(queue.push_control("{\"op\":\"a\"}"));
  for (std::uint8_t i = 0; i < 4; ++i)
    queue.push_data(foxglove_ws::message_data_header(1, i), payload_of(400, i));
  EXPECT_EQ(queue.dropped(), 2u);
  EXPECT_LE(queue.data_bytes(), 1000u);
  ASSERT_TRUE(queue.push_control("{\"op\":\"b\"}"));
  EXPECT_FALSE(queue.push_control("{\"op\":\"c\"}"));  // the owner closes such a client
  foxglove_ws::Outgoing out;
  ASSERT_TRUE(queue.pop(out));
  EXPECT_TRUE(out.text);
  EXPECT_EQ(out.control, "{\"op\":\"a\"}");
}

}  // namespace
}  // namespace naoloop
