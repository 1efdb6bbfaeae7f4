// Writes the seed inputs of fuzz_native_converter (one valid sample of each converted topic, with
// the target's leading topic byte) and of fuzz_foxglove_client (each kind of client message):
// `make_foxglove_fuzz_seeds tests/fuzz/corpus`. Its output is committed; run it again only when a
// format changes.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "platform/foxglove/view_samples.h"
#include "platform/recording/cdr_decode.h"

namespace {

void write(const std::string& path, std::uint8_t selector, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.put(static_cast<char>(selector));
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

template <typename Message>
void write_sample(const std::string& path, std::uint8_t topic, const Message& message) {
  const auto cdr = naoloop::recording::encode_cdr(message);
  write(path, topic, std::string(cdr.begin(), cdr.end()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_foxglove_fuzz_seeds CORPUS_DIR\n");
    return 2;
  }
  namespace test = naoloop::test;
  const std::string converter = std::string(argv[1]) + "/fuzz_native_converter/";
  write_sample(converter + "camera_image.cdr", 0, test::view_camera_image(1, 8, 4));
  write_sample(converter + "marker_detection.cdr", 1, test::view_marker_detection(1));
  write_sample(converter + "team_state.cdr", 2, test::view_team_state("nao-3", 2, 0.5, 1.0, 1));
  write_sample(converter + "team_decision.cdr", 3, test::view_team_decision(1));
  write_sample(converter + "calibration_status.cdr", 4, test::view_calibration_status(1));
  naoloop::msg::CalibrationOffsets result;
  result.robot_id("nao-3");
  result.rms_reprojection_px(0.4);
  naoloop::msg::ParameterEstimate p;
  p.name("LHipRoll");
  p.value_rad(0.01);
  result.parameters().push_back(p);
  write_sample(converter + "calibration_result.cdr", 5, result);
  const std::string client = std::string(argv[1]) + "/fuzz_foxglove_client/";
  write(client + "subscribe.txt", 0, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2}]})");
  write(client + "unsubscribe.txt", 0, R"({"op":"unsubscribe","subscriptionIds":[1,2]})");
  write(client + "advertise.txt", 0,
        R"({"op":"advertise","channels":[{"id":1,"topic":"t","encoding":"json"}]})");
  write(client + "not_json.txt", 0, "{\"op\":");
  write(client + "publish.bin", 1, std::string("\x01\x01\x00\x00\x00\x2a", 6));
  return 0;
}
