// A TopicDataType that carries a project type's serialized bytes untouched.
//
// Fast DDS 2.9 matches writers and readers by topic and type name, so RawPubSubType<JointStatePubSubType>
// registered as "naoloop::msg::JointState" talks to every ordinary JointState writer and reader.
// A reader gets the exact CDR bytes of each sample (the 4-byte encapsulation header included); a
// writer publishes given bytes as they are, so a replay is byte-identical to the recording.
// Received payloads end with the zero bytes (0 to 3) that pad the RTPS submessage to a multiple of
// 4; they are part of what crossed the wire, CDR readers ignore them, and republishing the bytes
// reproduces them exactly.
// Keys: samples are decoded into the generated type only to compute the instance key, through the
// generated PubSubType.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <vector>

namespace naoloop::dds {

// One sample as serialized bytes.
struct RawPayload {
  std::vector<std::uint8_t> cdr;  // encapsulation header + body, as on the wire
};

template <typename GeneratedPubSubType>
class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  using SerializedPayload_t = eprosima::fastrtps::rtps::SerializedPayload_t;
  using Message = typename GeneratedPubSubType::type;

  RawPubSubType() {
    setName(generated_.getName());
    m_typeSize = generated_.m_typeSize;
    m_isGetKeyDefined = generated_.m_isGetKeyDefined;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<RawPayload*>(data)->cdr;
    if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    // Byte 1 of the encapsulation header: 0x01 little endian (CDR_LE), 0x00 big endian (CDR_BE).
    payload->encapsulation = (bytes[1] & 0x01) != 0 ? CDR_LE : CDR_BE;
    return true;
  }

  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto& bytes = static_cast<RawPayload*>(data)->cdr;
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data]() { return static_cast<std::uint32_t>(static_cast<RawPayload*>(data)->cdr.size()); };
  }

  void* createData() override { return new RawPayload(); }
  void deleteData(void* data) override { delete static_cast<RawPayload*>(data); }

  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override {
    if (!m_isGetKeyDefined) return false;
    auto& bytes = static_cast<RawPayload*>(data)->cdr;
    SerializedPayload_t payload;
    // Borrow the bytes for deserialisation only; the payload must not free them.
    payload.data = bytes.data();
    payload.length = payload.max_size = static_cast<std::uint32_t>(bytes.size());
    Message message;
    const bool decoded = generated_.deserialize(&payload, &message);
    payload.data = nullptr;
    return decoded && generated_.getKey(&message, handle, force_md5);
  }

 private:
  GeneratedPubSubType generated_;
};

}  // namespace naoloop::dds
