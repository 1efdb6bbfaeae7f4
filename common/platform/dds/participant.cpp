#include "platform/dds/participant.h"

#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>

#include "platform/dds/dds_security.h"
#include "platform/dds/participant_id.h"
#include "platform/dds/topics.h"

namespace naoloop::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// The ids a participant of this profile may take so that its peers still find it: those its
// transports poll at each initial peer (maxInitialPeersRange); 0 when it uses no shared memory.
std::uint32_t shared_memory_participant_ids(const fdds::DomainParticipantQos& qos) {
  bool shared_memory = false;
  std::uint32_t polled = std::numeric_limits<std::uint32_t>::max();
  for (const auto& transport : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(transport)) {
      shared_memory = true;
    } else {
      polled = std::min(polled, transport->max_initial_peers_range());
    }
  }
  return shared_memory && polled != std::numeric_limits<std::uint32_t>::max() ? polled : 0;
}

// The participant ids this process's Participants hold, on any domain: Fast DDS's ids are
// process-wide, and it refuses (with an error in its log) an id the process holds already.
std::mutex g_held_ids_mutex;
std::multiset<std::uint32_t> g_held_ids;

// A participant's id: the last four bytes of its GUID prefix (Fast DDS's GuidUtils, host order).
std::uint32_t participant_id_of(const fdds::DomainParticipant& participant) {
  const auto& prefix = participant.guid().guidPrefix.value;
  std::uint32_t id = 0;
  std::copy(prefix + 8, prefix + 12, reinterpret_cast<unsigned char*>(&id));
  return id;
}

// Never the shared-memory port of a killed process (participant_id.h): the process's first
// participant on the domain takes the lowest id that has no port and that the process does not
// hold. The ids of its later participants there are Fast DDS's (it knows which ids this process
// holds). nullptr when no such id is left or every one was refused: the caller lets Fast DDS choose.
fdds::DomainParticipant* create_on_an_unused_port(fdds::DomainParticipantFactory& factory,
                                                  fdds::DomainId_t domain, fdds::DomainParticipantQos qos,
                                                  fdds::DomainParticipantListener* listener,
                                                  const fdds::StatusMask& mask) {
  if (qos.wire_protocol().participant_id >= 0 || !factory.lookup_participants(domain).empty()) return nullptr;
  std::set<std::uint32_t> held;
  {
    const std::lock_guard<std::mutex> lock(g_held_ids_mutex);
    held.insert(g_held_ids.begin(), g_held_ids.end());
  }
  for (const std::uint32_t id : unused_shared_memory_participant_ids(static_cast<std::uint32_t>(domain),
                                                                     shared_memory_participant_ids(qos))) {
    if (held.count(id) != 0) continue;
    qos.wire_protocol().participant_id = static_cast<std::int32_t>(id);
    if (auto* participant = factory.create_participant(domain, qos, listener, mask)) return participant;
  }
  return nullptr;
}

}  // namespace

const TopicSpec* find_topic(std::string_view name) {
  for (const TopicSpec& spec : topics::kAll) {
    if (spec.name == name) return &spec;
    const auto slash = spec.name.find('/');
    if (spec.name.substr(slash + 1) == name) return &spec;
  }
  return nullptr;
}

Participant::Participant(const DdsOptions& options, const std::string& name,
                         fdds::DomainParticipantListener* listener)
    : options_(options) {
  load_dds_profiles(options_);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // The QoS comes from the XML profile; only the participant's name is set here.
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("DDS participant profile '") + kParticipantProfile +
                             "' not found in " + transport_profile_path(options_.profile));
  }
  qos.name(name);
  apply_discovery_server(options_, qos);  // --discovery-server: a client of that server
  apply_security_options(options_, qos);  // --security DIR: checked files, the secure profile's plugins
  // The listener hears discovery; data callbacks stay with the readers' own listeners.
  fdds::StatusMask mask = fdds::StatusMask::all();
  mask >> fdds::StatusMask::data_available() >> fdds::StatusMask::data_on_readers();
  const auto mask_or_none = listener != nullptr ? mask : fdds::StatusMask::none();
  const auto domain = static_cast<fdds::DomainId_t>(options_.domain_id);
  participant_ = create_on_an_unused_port(*factory, domain, qos, listener, mask_or_none);
  if (participant_ == nullptr)
    participant_ = factory->create_participant(domain, qos, listener, mask_or_none);
  if (participant_ == nullptr) {
    throw std::runtime_error(
        "could not create a DDS participant on domain " + std::to_string(options_.domain_id) +
        " with profile " + options_.profile +
        (options_.security_dir.empty()
             ? ""
             : " and the security directory " + options_.security_dir + " (Fast DDS's log says why)"));
  }
  participant_id_ = participant_id_of(*participant_);
  const std::lock_guard<std::mutex> lock(g_held_ids_mutex);
  g_held_ids.insert(participant_id_);
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  {
    const std::lock_guard<std::mutex> lock(g_held_ids_mutex);
    g_held_ids.erase(g_held_ids.find(participant_id_));
  }
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* create_topic(fdds::DomainParticipant& participant, const TopicSpec& spec,
                          fdds::TypeSupport type) {
  const std::string type_name(spec.type_name);
  if (type.get_type_name() != type_name) {
    throw std::logic_error("topic " + std::string(spec.name) + " expects type " + type_name + ", given " +
                           type.get_type_name());
  }
  if (type.register_type(&participant) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("could not register DDS type " + type_name);
  }
  auto* topic = participant.create_topic(std::string(spec.name), type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("could not create DDS topic " + std::string(spec.name));
  return topic;
}

}  // namespace naoloop::dds
