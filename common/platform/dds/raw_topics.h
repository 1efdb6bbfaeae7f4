// Raw readers and writers on any project topic: samples travel as their CDR bytes (see
// raw_payload_type.h), QoS comes from the topic's profiles as everywhere else. Used by the
// recorder, the replayer and `naoloop bag`.
#pragma once

#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "platform/dds/participant.h"
#include "platform/dds/raw_payload_type.h"
#include "platform/dds/topics.h"

namespace naoloop::dds {

// True if `type_name` is one of the project's types this file knows how to carry raw.
bool has_raw_type(std::string_view type_name);

// The topic for `spec` with its raw type registered; throws std::invalid_argument if the topic's
// type is not one of the project's.
eprosima::fastdds::dds::Topic& raw_topic(Participant& participant, const TopicSpec& spec);

// The sample decoded as its project type and shown as JSON (json_codec.h); throws
// std::invalid_argument for an unknown type and std::runtime_error if the bytes do not decode.
nlohmann::ordered_json raw_to_json(std::string_view type_name, const std::uint8_t* data, std::size_t size,
                                   bool with_image_data = false);

class RawWriter {
 public:
  // Creates the writer from `spec.writer_profile` (or `profile_override` if not empty).
  RawWriter(Participant& participant, const TopicSpec& spec, const std::string& profile_override = "");
  ~RawWriter();
  RawWriter(const RawWriter&) = delete;
  RawWriter& operator=(const RawWriter&) = delete;

  // Publishes the bytes as one sample; false if Fast DDS refused it.
  bool write(RawPayload& payload);
  int matched_readers() const;
  // Waits up to `timeout_s` until every matched reliable reader acknowledged what was written.
  bool wait_for_acknowledgments(double timeout_s);
  const TopicSpec& spec() const { return spec_; }
  eprosima::fastdds::dds::DataWriter& get() { return *writer_; }

 private:
  Participant& participant_;
  TopicSpec spec_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

class RawReader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  // Called on Fast DDS's listener thread for every valid sample; the payload may be moved from.
  using Callback = std::function<void(RawPayload&, const eprosima::fastdds::dds::SampleInfo&)>;

  RawReader(Participant& participant, const TopicSpec& spec, Callback callback,
            const std::string& profile_override = "");
  ~RawReader() override;
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;

  int matched_writers() const;
  const TopicSpec& spec() const { return spec_; }
  eprosima::fastdds::dds::DataReader& get() { return *reader_; }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

  Participant& participant_;
  TopicSpec spec_;
  Callback callback_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

// Nanoseconds of a Fast DDS time (0 for an invalid time).
std::uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& time);

}  // namespace naoloop::dds
