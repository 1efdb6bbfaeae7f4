#include "platform/foxglove/native_recording.h"

namespace naoloop::foxglove {

std::uint16_t NativeRecording::channel_id(const NativeChannel& channel) {
  const auto known = channel_ids_.find(&channel);
  if (known != channel_ids_.end()) return known->second;
  auto schema = schema_ids_.find(channel.schema_name);
  if (schema == schema_ids_.end()) {
    const auto id = mcap_.add_schema(channel.schema_name, kJsonSchemaEncoding, channel.schema);
    schema = schema_ids_.emplace(channel.schema_name, id).first;
  }
  const auto id = mcap_.add_channel(schema->second, channel.topic, kJsonEncoding, {});
  channel_ids_.emplace(&channel, id);
  return id;
}

bool NativeRecording::write(std::string_view topic, const std::uint8_t* cdr, std::size_t size,
                            std::uint64_t log_time_ns, std::uint64_t publish_time_ns) {
  return converter_.convert(topic, cdr, size, nullptr, [&](const NativeMessage& message) {
    const std::uint16_t id = channel_id(*message.channel);
    mcap_.write(id, sequences_[id]++, log_time_ns, publish_time_ns,
                reinterpret_cast<const std::uint8_t*>(message.json.data()), message.json.size());
    ++messages_written_;
    bytes_written_ += message.json.size();
  });
}

}  // namespace naoloop::foxglove
