// Which DDS domain and which transport profile a process uses.
//
// Every naoloop participant takes its transports from one of the XML files in config/dds/ and its
// QoS from config/dds/qos.xml. Selection, strongest first:
//   --domain N / --dds-profile NAME|FILE on the command line,
//   NAOLOOP_DOMAIN / NAOLOOP_DDS_PROFILE in the environment,
//   domain 0 and the "loopback" profile.
// Profile names: loopback (default; nothing leaves 127.0.0.1), lan (real robots on a network),
// discovery-client (through a Fast DDS Discovery Server). Anything with a '/' or ending in .xml
// is a path to a profile file that must define the participant profile "naoloop_participant".
// The Discovery Server's address, strongest first: --discovery-server, NAOLOOP_DISCOVERY_SERVER,
// ROS_DISCOVERY_SERVER; set, it makes the participant a discovery client of that server whatever
// the profile's discovery (the profile still chooses the transports). Unset, the profile decides
// (discovery-client: a server on 127.0.0.1:11811).
// NAOLOOP_CONFIG_DIR overrides where config/ is found.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace naoloop::dds {

inline constexpr int kMaxDomainId = 232;  // RTPS port arithmetic limit for the default port base
inline constexpr const char* kParticipantProfile = "naoloop_participant";

struct DdsOptions {
  DdsOptions() = default;
  DdsOptions(int domain, std::string profile_name) : domain_id(domain), profile(std::move(profile_name)) {}

  int domain_id = 0;
  std::string profile = "loopback";  // a profile name or a path to an XML file
  // Discovery Server(s) in the ROS_DISCOVERY_SERVER syntax: "IP[:PORT]" (port 11811 if omitted),
  // several separated by ';' where the position is the server id (fastdds discovery -i ID).
  // Empty: the profile's own discovery.
  std::string discovery_server;
  // For tools that watch discovery (naoloop topics): as a discovery client, be told of every
  // participant (SUPER_CLIENT), not only of those whose topics match this participant's own.
  bool watch_all = false;
  // DDS Security (dds_security.h): the team security directory; empty: no security. The identity in
  // it; empty: the directory's only one.
  std::string security_dir;
  std::string security_identity;
};

// The config/ directory: NAOLOOP_CONFIG_DIR if set, else the source tree's config/.
std::string config_dir();

// Resolves options from explicit values (flags) over the environment over defaults.
// Throws std::invalid_argument naming the bad value (domain out of range, unknown profile,
// unparsable discovery server list).
DdsOptions resolve_dds_options(std::optional<int> domain_flag, std::optional<std::string> profile_flag,
                               std::optional<std::string> discovery_server_flag = std::nullopt);

// Makes `qos` (a participant QoS read from the profile) a discovery client of
// options.discovery_server (left alone when that is empty), and with watch_all a discovery
// client a super client. Throws std::invalid_argument if the server list does not parse.
void apply_discovery_server(const DdsOptions& options, eprosima::fastdds::dds::DomainParticipantQos& qos);

// Path of the transport profile file for `profile` (a known name or a file path); throws
// std::invalid_argument if the name is unknown or the file does not exist.
std::string transport_profile_path(const std::string& profile);

// Path of the QoS profiles file.
std::string qos_profile_path();

// Loads qos.xml and the transport file into Fast DDS once per process (repeat calls with the same
// files are no-ops). Throws std::runtime_error if Fast DDS rejects a file.
void load_dds_profiles(const DdsOptions& options);

}  // namespace naoloop::dds
