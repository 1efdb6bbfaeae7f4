#include "platform/dds/raw_topics.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "platform/dds/json_codec.h"
#include "platform/dds/messages.h"
#include "platform/recording/cdr_decode.h"

namespace naoloop::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// One entry per project type: how to register its raw type and how to show a sample as JSON.
struct RawType {
  std::string_view type_name;
  fdds::Topic& (*topic)(Participant&, const TopicSpec&);
  nlohmann::ordered_json (*to_json)(const std::uint8_t*, std::size_t, bool with_image_data);
};

template <typename PubSubType>
fdds::Topic& topic_of(Participant& participant, const TopicSpec& spec) {
  return participant.topic<RawPubSubType<PubSubType>>(spec);
}

template <typename PubSubType>
nlohmann::ordered_json json_of(const std::uint8_t* data, std::size_t size, bool with_image_data) {
  typename PubSubType::type message;
  if (!recording::decode_cdr(data, size, message)) {
    throw std::runtime_error(std::string("a sample does not decode as ") + PubSubType().getName());
  }
  return json_view(message, with_image_data);
}

// Derived from the wire-type list (wire_types.h).
#define NAOLOOP_RAW_TYPE(Type)                                                   \
  RawType{WireType<msg::Type>::name, &topic_of<WireType<msg::Type>::PubSubType>, \
          &json_of<WireType<msg::Type>::PubSubType>},
const RawType kRawTypes[] = {NAOLOOP_WIRE_TYPES(NAOLOOP_RAW_TYPE)};
#undef NAOLOOP_RAW_TYPE

const RawType& raw_type(std::string_view type_name) {
  for (const auto& t : kRawTypes) {
    if (t.type_name == type_name) return t;
  }
  throw std::invalid_argument("no raw type for " + std::string(type_name));
}

}  // namespace

bool has_raw_type(std::string_view type_name) {
  return std::any_of(std::begin(kRawTypes), std::end(kRawTypes),
                     [&](const RawType& t) { return t.type_name == type_name; });
}

fdds::Topic& raw_topic(Participant& participant, const TopicSpec& spec) {
  return raw_type(spec.type_name).topic(participant, spec);
}

nlohmann::ordered_json raw_to_json(std::string_view type_name, const std::uint8_t* data, std::size_t size,
                                   bool with_image_data) {
  return raw_type(type_name).to_json(data, size, with_image_data);
}

std::uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& time) {
  if (time.seconds() < 0) return 0;
  return static_cast<std::uint64_t>(time.seconds()) * 1'000'000'000ull + time.nanosec();
}

// --- RawWriter ---

RawWriter::RawWriter(Participant& participant, const TopicSpec& spec, const std::string& profile_override)
    : participant_(participant), spec_(spec) {
  auto& dp = participant_.get();
  auto& topic = raw_topic(participant_, spec_);
  publisher_ = dp.create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (publisher_ == nullptr) throw std::runtime_error("could not create a DDS publisher");
  const std::string profile = profile_override.empty() ? std::string(spec.writer_profile) : profile_override;
  writer_ = publisher_->create_datawriter_with_profile(&topic, profile);
  if (writer_ == nullptr) {
    dp.delete_publisher(publisher_);
    throw std::runtime_error("could not create a raw DDS writer for " + std::string(spec.name) +
                             " with profile '" + profile + "'");
  }
}

RawWriter::~RawWriter() {
  publisher_->delete_datawriter(writer_);
  participant_.get().delete_publisher(publisher_);
}

bool RawWriter::write(RawPayload& payload) { return writer_->write(&payload); }

int RawWriter::matched_readers() const {
  fdds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

bool RawWriter::wait_for_acknowledgments(double timeout_s) {
  return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
         ReturnCode_t::RETCODE_OK;
}

// --- RawReader ---

RawReader::RawReader(Participant& participant, const TopicSpec& spec, Callback callback,
                     const std::string& profile_override)
    : participant_(participant), spec_(spec), callback_(std::move(callback)) {
  auto& dp = participant_.get();
  auto& topic = raw_topic(participant_, spec_);
  subscriber_ = dp.create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (subscriber_ == nullptr) throw std::runtime_error("could not create a DDS subscriber");
  const std::string profile = profile_override.empty() ? std::string(spec.reader_profile) : profile_override;
  reader_ =
      subscriber_->create_datareader_with_profile(&topic, profile, this, fdds::StatusMask::data_available());
  if (reader_ == nullptr) {
    dp.delete_subscriber(subscriber_);
    throw std::runtime_error("could not create a raw DDS reader for " + std::string(spec.name) +
                             " with profile '" + profile + "'");
  }
}

RawReader::~RawReader() {
  reader_->set_listener(nullptr);
  subscriber_->delete_datareader(reader_);
  participant_.get().delete_subscriber(subscriber_);
}

int RawReader::matched_writers() const {
  fdds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return status.current_count;
}

void RawReader::on_data_available(fdds::DataReader* reader) {
  RawPayload payload;  // per call: transports may deliver on more than one thread
  fdds::SampleInfo info;
  while (reader->take_next_sample(&payload, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) callback_(payload, info);
  }
}

}  // namespace naoloop::dds
