#include "platform/dds/participant.h"

#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <limits>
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
  // Never the shared-memory port of a killed process (participant_id.h). Only for the process's
  // first participant on the domain: the ids of the others are Fast DDS's (it knows which ids this
  // process holds); and if the id is taken after all (by a participant without shared memory),
  // Fast DDS chooses.
  if (qos.wire_protocol().participant_id < 0 && factory->lookup_participants(domain).empty()) {
    if (const auto id = unused_shared_memory_participant_id(static_cast<std::uint32_t>(options_.domain_id),
                                                            shared_memory_participant_ids(qos))) {
      qos.wire_protocol().participant_id = static_cast<std::int32_t>(*id);
      participant_ = factory->create_participant(domain, qos, listener, mask_or_none);
      qos.wire_protocol().participant_id = -1;
    }
  }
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
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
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
