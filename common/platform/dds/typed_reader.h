// RAII typed DataReader with an optional callback per valid sample, QoS from the topic's profile.
//
// With a callback, samples are delivered on Fast DDS's listener thread as they arrive; without
// one, take() drains them on the caller's thread.
#pragma once

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "platform/dds/participant.h"

namespace naoloop::dds {

template <typename Message, typename PubSubType>
class TypedReader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Callback = std::function<void(const Message&, const eprosima::fastdds::dds::SampleInfo&)>;

  // The topic's type is part of its C++ type (topics.h): a reader of another type does not compile on it.
  TypedReader(Participant& participant, const Topic<Message>& spec, Callback callback = nullptr,
              const std::string& profile_override = "")
      : participant_(participant), callback_(std::move(callback)) {
    auto& dp = participant_.get();
    subscriber_ = dp.create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
    if (subscriber_ == nullptr) throw std::runtime_error("could not create a DDS subscriber");
    const std::string profile =
        profile_override.empty() ? std::string(spec.reader_profile) : profile_override;
    auto& topic = participant_.topic<PubSubType>(spec);
    auto mask = callback_ ? eprosima::fastdds::dds::StatusMask::data_available()
                          : eprosima::fastdds::dds::StatusMask::none();
    reader_ = subscriber_->create_datareader_with_profile(&topic, profile, callback_ ? this : nullptr, mask);
    if (reader_ == nullptr) {
      dp.delete_subscriber(subscriber_);
      throw std::runtime_error("could not create a DDS reader for " + std::string(spec.name) +
                               " with profile '" + profile + "'");
    }
  }
  ~TypedReader() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
    participant_.get().delete_subscriber(subscriber_);
  }
  TypedReader(const TypedReader&) = delete;
  TypedReader& operator=(const TypedReader&) = delete;

  // Takes every valid sample waiting in the reader.
  std::vector<Message> take() {
    std::vector<Message> out;
    Message message;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&message, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) out.push_back(message);
    }
    return out;
  }

  // Waits up to `timeout_s` for unread data; true if there is some.
  bool wait_for_data(double timeout_s) {
    return reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(timeout_s));
  }

  int matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

  eprosima::fastdds::dds::DataReader& get() { return *reader_; }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Message message;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&message, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) callback_(message, info);
    }
  }

  Participant& participant_;
  Callback callback_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace naoloop::dds
