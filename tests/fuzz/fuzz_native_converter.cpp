// A DDS sample of any bytes, converted to Foxglove-native messages (common/platform/foxglove):
// the converter reports bytes that do not decode, never throws or crashes, and every message it
// gives is valid JSON (UTF-8 included) on a bounded set of channels. The first byte chooses the
// topic, the rest is the sample's CDR.
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "platform/foxglove/native_converter.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kTopics[] = {"naoloop/camera_image",       "naoloop/marker_detection",
                                        "naoloop/team_state",         "naoloop/team_decision",
                                        "naoloop/calibration_status", "naoloop/calibration_result"};
  if (size < 1) return 0;
  static naoloop::foxglove::NativeConverter converter;  // kept across inputs: its channels stay bounded
  static std::set<std::string> topics;
  converter.convert(kTopics[data[0] % 6], data + 1, size - 1, nullptr,
                    [](const naoloop::foxglove::NativeMessage& message) {
                      if (nlohmann::json::parse(message.json, nullptr, false).is_discarded()) std::abort();
                      topics.insert(message.channel->topic);
                    });
  if (topics.size() > naoloop::foxglove::NativeConverter::kMaxChannels) std::abort();
  return 0;
}
