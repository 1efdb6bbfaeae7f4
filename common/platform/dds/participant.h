// RAII DomainParticipant built from the project's XML profiles.
//
// The constructor loads the profiles (see dds_options.h), creates the participant from the profile
// "naoloop_participant" with the process's name, and throws on failure. Topics are created once per
// participant and shared by its writers and readers. The destructor deletes every contained entity.
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/dds/topics.h"

namespace naoloop::dds {

class Participant {
 public:
  // `name` identifies the process in discovery (e.g. "sensing/nao-7"). `listener` (optional,
  // not owned, must outlive the participant) receives discovery callbacks.
  Participant(const DdsOptions& options, const std::string& name,
              eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant& get() { return *participant_; }
  const DdsOptions& options() const { return options_; }

  // The topic for `spec`, registering its type `PubSubType` on first use.
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic& topic(const TopicSpec& spec) {
    return topic_impl(spec, [] { return eprosima::fastdds::dds::TypeSupport(new PubSubType()); });
  }

 private:
  template <typename MakeType>
  eprosima::fastdds::dds::Topic& topic_impl(const TopicSpec& spec, MakeType make_type);

  DdsOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::uint32_t participant_id_ = 0;  // Fast DDS's, process-wide (participant_id.h)
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

// Creates the topic for `spec`; throws if the type cannot be registered or the topic created.
eprosima::fastdds::dds::Topic* create_topic(eprosima::fastdds::dds::DomainParticipant& participant,
                                            const TopicSpec& spec, eprosima::fastdds::dds::TypeSupport type);

template <typename MakeType>
eprosima::fastdds::dds::Topic& Participant::topic_impl(const TopicSpec& spec, MakeType make_type) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(std::string(spec.name));
  if (it != topics_.end()) return *it->second;
  auto* topic = create_topic(*participant_, spec, make_type());
  topics_.emplace(std::string(spec.name), topic);
  return *topic;
}

}  // namespace naoloop::dds
