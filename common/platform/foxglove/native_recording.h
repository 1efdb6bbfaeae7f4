// The native channels in a recording (`naoloop record --foxglove`): each recorded sample is also
// converted (native_converter.h) and its messages are written beside it, on channels of message
// encoding "json" with their JSON schemas (schema encoding "jsonschema"), made at their first
// message. A recording dropped into Foxglove then shows the images, the corners and the field
// without set-up. The log and publish times are the sample's.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "platform/foxglove/native_converter.h"
#include "platform/recording/mcap_writer.h"

namespace naoloop::foxglove {

class NativeRecording {
 public:
  explicit NativeRecording(recording::McapWriter& mcap) : mcap_(mcap) {}

  // Writes the native messages of the sample `cdr` of `topic`; false if it does not decode.
  bool write(std::string_view topic, const std::uint8_t* cdr, std::size_t size, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns);

  std::uint64_t messages_written() const { return messages_written_; }
  std::uint64_t bytes_written() const { return bytes_written_; }

 private:
  std::uint16_t channel_id(const NativeChannel& channel);

  recording::McapWriter& mcap_;
  NativeConverter converter_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::map<const NativeChannel*, std::uint16_t> channel_ids_;
  std::map<std::uint16_t, std::uint32_t> sequences_;
  std::uint64_t messages_written_ = 0;
  std::uint64_t bytes_written_ = 0;
};

}  // namespace naoloop::foxglove
