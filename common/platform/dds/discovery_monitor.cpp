#include "platform/dds/discovery_monitor.h"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <sstream>

namespace naoloop::dds {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

template <typename T>
std::string str(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void append_locators(const rtps::RemoteLocatorList& list, std::vector<std::string>& out) {
  for (const auto& locator : list.unicast) out.push_back(str(locator));
  for (const auto& locator : list.multicast) out.push_back(str(locator));
}

}  // namespace

bool is_local_locator(const std::string& locator) {
  return locator.rfind("SHM:", 0) == 0 || locator.find("[127.") != std::string::npos;
}

void DiscoveryMonitor::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                rtps::ParticipantDiscoveryInfo&& info) {
  const std::string prefix = str(info.info.m_guid.guidPrefix);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT) {
    DiscoveredParticipant p;
    p.guid_prefix = prefix;
    p.name = info.info.m_participantName.to_string();
    append_locators(info.info.metatraffic_locators, p.locators);
    append_locators(info.info.default_locators, p.locators);
    participants_[prefix] = std::move(p);
  } else {
    participants_.erase(prefix);
  }
}

void DiscoveryMonitor::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                              rtps::WriterDiscoveryInfo&& info) {
  const std::string topic = info.info.topicName().to_string();
  const std::string guid = str(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  auto& entry = topics_[topic];
  entry.name = topic;
  entry.type_name = info.info.typeName().to_string();
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
    entry.writers.erase(guid);
    return;
  }
  entry.writers.insert(guid);
  auto participant = participants_.find(str(info.info.guid().guidPrefix));
  if (participant != participants_.end()) entry.writer_participants.insert(participant->second.name);
}

void DiscoveryMonitor::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                               rtps::ReaderDiscoveryInfo&& info) {
  const std::string topic = info.info.topicName().to_string();
  const std::string guid = str(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  auto& entry = topics_[topic];
  entry.name = topic;
  entry.type_name = info.info.typeName().to_string();
  if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) {
    entry.readers.erase(guid);
  } else {
    entry.readers.insert(guid);
  }
}

std::vector<DiscoveredTopic> DiscoveryMonitor::topics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<DiscoveredTopic> out;
  for (const auto& [name, topic] : topics_) out.push_back(topic);
  return out;
}

std::vector<DiscoveredParticipant> DiscoveryMonitor::participants() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<DiscoveredParticipant> out;
  for (const auto& [prefix, p] : participants_) out.push_back(p);
  return out;
}

}  // namespace naoloop::dds
