#include "platform/dds/dds_options.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include "platform/config/xml_text.h"
#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"
#include "platform/util/integer_text.h"

namespace naoloop::dds {
namespace {

const std::map<std::string, std::string>& known_profiles() {
  static const std::map<std::string, std::string> kProfiles = {
      {"loopback", "loopback.xml"},
      {"lan", "lan.xml"},
      {"discovery-client", "discovery_client.xml"},
  };
  return kProfiles;
}

std::optional<std::string> env(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

// A domain id from a flag or the environment: one whole number in 0..kMaxDomainId, else an
// InputError naming `source`.
int parse_domain(const std::string& text, const std::string& source) {
  return util::integer_from_text<int>(text, source, "", 0, kMaxDomainId);
}

// Parses a ROS_DISCOVERY_SERVER style list with Fast DDS's own parser.
eprosima::fastdds::rtps::RemoteServerList_t parse_discovery_server(const std::string& list,
                                                                   const std::string& source) {
  eprosima::fastdds::rtps::RemoteServerList_t servers;
  if (!eprosima::fastdds::rtps::load_environment_server_info(list, servers) || servers.empty()) {
    throw std::invalid_argument(source + ": discovery server '" + list +
                                "' is not a list of IP[:PORT] separated by ';' (e.g. 192.168.1.10:11811)");
  }
  return servers;
}

}  // namespace

std::string config_dir() { return util::config_dir(); }

DdsOptions resolve_dds_options(std::optional<int> domain_flag, std::optional<std::string> profile_flag,
                               std::optional<std::string> discovery_server_flag) {
  DdsOptions options;
  if (domain_flag) {
    options.domain_id = parse_domain(std::to_string(*domain_flag), "--domain");
  } else if (auto text = env("NAOLOOP_DOMAIN")) {
    options.domain_id = parse_domain(*text, "NAOLOOP_DOMAIN");
  }
  if (profile_flag) {
    options.profile = *profile_flag;
  } else if (auto text = env("NAOLOOP_DDS_PROFILE")) {
    options.profile = *text;
  }
  transport_profile_path(options.profile);  // validates
  std::string server_source = "--discovery-server";
  if (discovery_server_flag) {
    options.discovery_server = *discovery_server_flag;
  } else {
    for (const char* name : {"NAOLOOP_DISCOVERY_SERVER", "ROS_DISCOVERY_SERVER"}) {
      if (auto text = env(name)) {
        options.discovery_server = *text;
        server_source = name;
        break;
      }
    }
  }
  if (!options.discovery_server.empty()) parse_discovery_server(options.discovery_server, server_source);
  return options;
}

void apply_discovery_server(const DdsOptions& options, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  if (!options.discovery_server.empty()) {
    discovery.discoveryProtocol = DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers = parse_discovery_server(options.discovery_server, "discovery server");
  }
  // A plain client hears only of participants with matching endpoints (Discovery Server v2).
  if (options.watch_all && discovery.discoveryProtocol == DiscoveryProtocol_t::CLIENT) {
    discovery.discoveryProtocol = DiscoveryProtocol_t::SUPER_CLIENT;
  }
}

std::string transport_profile_path(const std::string& profile) {
  namespace fs = std::filesystem;
  const bool is_path = profile.find('/') != std::string::npos ||
                       (profile.size() > 4 && profile.compare(profile.size() - 4, 4, ".xml") == 0);
  std::string path;
  if (is_path) {
    path = profile;
  } else {
    auto it = known_profiles().find(profile);
    if (it == known_profiles().end()) {
      std::string names;
      for (const auto& [name, file] : known_profiles()) names += (names.empty() ? "" : ", ") + name;
      throw util::InputError("--dds-profile", "",
                             "unknown DDS profile '" + profile +
                                 "' (from --dds-profile or $NAOLOOP_DDS_PROFILE; known: " + names +
                                 ", or a path to an XML file)");
    }
    path = util::config_path("dds/" + it->second);
  }
  if (!fs::is_regular_file(path)) {
    throw util::InputError(path, "", "no such DDS profile file (from --dds-profile or $NAOLOOP_DDS_PROFILE)");
  }
  return path;
}

std::string qos_profile_path() { return util::config_path("dds/qos.xml"); }

void load_dds_profiles(const DdsOptions& options) {
  static std::mutex mutex;
  static std::string loaded_transport_file;
  const std::string transport_file = transport_profile_path(options.profile);
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded_transport_file == transport_file) return;
  if (!loaded_transport_file.empty()) {
    // Both files would define the participant profile "naoloop_participant".
    throw std::runtime_error("this process already uses the DDS profile '" + loaded_transport_file +
                             "'; it cannot switch to '" + transport_file + "'");
  }
  auto* factory = eprosima::fastdds::dds::DomainParticipantFactory::get_instance();
  for (const std::string& file : {qos_profile_path(), transport_file}) {
    // Checked first (UTF-8, no NUL, well-formed, bounded: config/xml_text.h); Fast DDS then parses
    // the very text that was checked.
    const std::string xml = config::read_xml_file(file);
    if (factory->load_XML_profiles_string(xml.c_str(), xml.size()) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      // Bad input, not a failure: a file named by --dds-profile or $NAOLOOP_DDS_PROFILE, or the
      // project's QoS profiles in the configuration directory.
      const std::string named_by =
          file == transport_file ? "--dds-profile or $NAOLOOP_DDS_PROFILE" : "the configuration";
      throw util::InputError(file, "", "Fast DDS rejects this file as a profile (named by " + named_by + ")");
    }
  }
  loaded_transport_file = transport_file;
}

}  // namespace naoloop::dds
