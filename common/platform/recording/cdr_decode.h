// Typed access to recorded CDR messages, for offline tools (e.g. recalibration from a recording):
//
//   McapReader reader("session.mcap");
//   for_each_decoded<msg::CalibrationSamplePubSubType>(reader, "naoloop/calibration_sample",
//       [&](const msg::CalibrationSample& sample, const MessageView& view) { ... });
//
// Header-only; the caller links the generated types (naoloop_idl). The payloads are the wire bytes
// Fast DDS carried: a 4-byte encapsulation header, then the body in classic CDR.
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <cstdint>
#include <string>
#include <vector>

#include "platform/recording/mcap_reader.h"

namespace naoloop::recording {

// Deserialises `size` bytes of CDR with its encapsulation header into `out`; false if they do
// not decode as a Message.
template <typename Message>
bool decode_cdr(const std::uint8_t* data, std::size_t size, Message& out) {
  if (size < 4) return false;
  // FastBuffer wants a mutable pointer; deserialisation only reads through it.
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<std::uint8_t*>(data)), size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    out.deserialize(cdr);
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
  return true;
}

// The CDR bytes Fast DDS would put on the wire for `message` (little-endian encapsulation).
template <typename Message>
std::vector<std::uint8_t> encode_cdr(const Message& message) {
  std::vector<std::uint8_t> bytes(Message::getCdrSerializedSize(message) + 4);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  message.serialize(cdr);
  bytes.resize(cdr.getSerializedDataLength());
  return bytes;
}

// Calls `fn(const Message&, const MessageView&)` for every message on `topic` (in log-time order),
// decoded as PubSubType::type; returns how many. A topic that is not in the file gives 0. Throws
// McapError if the topic's schema names another type or a payload does not decode.
template <typename PubSubType, typename Fn>
std::size_t for_each_decoded(const McapReader& reader, const std::string& topic, Fn&& fn) {
  using Message = typename PubSubType::type;
  const Channel* channel = reader.channel_for_topic(topic);
  if (channel == nullptr) return 0;
  const std::string type_name = PubSubType().getName();
  const Schema* schema = reader.schema_of(*channel);
  if (schema == nullptr || schema->name != type_name || channel->message_encoding != "cdr") {
    throw McapError(reader.path() + ": topic " + topic + " holds " +
                    (schema == nullptr ? std::string("schemaless") : schema->name) + " in " +
                    channel->message_encoding + ", not " + type_name + " in cdr");
  }
  std::size_t count = 0;
  reader.for_each_message({topic}, [&](const MessageView& view) {
    Message message;
    if (!decode_cdr(view.data, view.size, message)) {
      throw McapError(reader.path() + ": a message on " + topic + " does not decode as " + type_name);
    }
    fn(static_cast<const Message&>(message), view);
    ++count;
  });
  return count;
}

// Every message on `topic`, decoded.
template <typename PubSubType>
std::vector<typename PubSubType::type> read_all(const McapReader& reader, const std::string& topic) {
  std::vector<typename PubSubType::type> out;
  for_each_decoded<PubSubType>(reader, topic,
                               [&](const auto& message, const MessageView&) { out.push_back(message); });
  return out;
}

}  // namespace naoloop::recording
