// RAII typed DataWriter: one publisher and one writer for one topic, QoS from the topic's profile.
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <stdexcept>
#include <string>

#include "platform/dds/participant.h"

namespace naoloop::dds {

// The topic's type is part of its C++ type (topics.h): a writer of another type does not compile on it.
template <typename Message, typename PubSubType>
class TypedWriter {
 public:
  // Creates the writer from `spec.writer_profile` (or `profile_override` if not empty).
  TypedWriter(Participant& participant, const Topic<Message>& spec, const std::string& profile_override = "")
      : participant_(participant) {
    auto& dp = participant_.get();
    publisher_ = dp.create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
    if (publisher_ == nullptr) throw std::runtime_error("could not create a DDS publisher");
    const std::string profile =
        profile_override.empty() ? std::string(spec.writer_profile) : profile_override;
    auto& topic = participant_.topic<PubSubType>(spec);
    writer_ = publisher_->create_datawriter_with_profile(&topic, profile);
    if (writer_ == nullptr) {
      dp.delete_publisher(publisher_);
      throw std::runtime_error("could not create a DDS writer for " + std::string(spec.name) +
                               " with profile '" + profile + "'");
    }
  }
  ~TypedWriter() {
    publisher_->delete_datawriter(writer_);
    participant_.get().delete_publisher(publisher_);
  }
  TypedWriter(const TypedWriter&) = delete;
  TypedWriter& operator=(const TypedWriter&) = delete;

  // Publishes one sample; false if Fast DDS refused it (e.g. a reliable writer's history is full).
  bool write(const Message& message) { return writer_->write(const_cast<Message*>(&message)); }

  // Number of readers currently matched.
  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  eprosima::fastdds::dds::DataWriter& get() { return *writer_; }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace naoloop::dds
