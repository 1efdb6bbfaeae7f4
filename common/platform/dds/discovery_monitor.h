// Watches discovery on a domain: which participants, writers and readers exist, on which topics,
// with which types, and which locators each participant announces.
#pragma once

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace naoloop::dds {

struct DiscoveredTopic {
  std::string name;
  std::string type_name;
  std::set<std::string> writers;              // writer GUIDs
  std::set<std::string> readers;              // reader GUIDs
  std::set<std::string> writer_participants;  // participant names that write it
};

struct DiscoveredParticipant {
  std::string guid_prefix;
  std::string name;
  std::vector<std::string> locators;  // "UDPv4:[127.0.0.1]:7411", "SHM:[...]:..." (metatraffic + default)
};

class DiscoveryMonitor : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  std::vector<DiscoveredTopic> topics() const;
  std::vector<DiscoveredParticipant> participants() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, DiscoveredTopic> topics_;
  std::map<std::string, DiscoveredParticipant> participants_;  // by GUID prefix
};

// True if a locator string names shared memory or a 127.x address: traffic that stays on this host.
bool is_local_locator(const std::string& locator);

}  // namespace naoloop::dds
