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
// NAOLOOP_CONFIG_DIR overrides where config/ is found.
#pragma once

#include <optional>
#include <string>

namespace naoloop::dds {

inline constexpr int kMaxDomainId = 232;  // RTPS port arithmetic limit for the default port base
inline constexpr const char* kParticipantProfile = "naoloop_participant";

struct DdsOptions {
  int domain_id = 0;
  std::string profile = "loopback";  // a profile name or a path to an XML file
};

// The config/ directory: NAOLOOP_CONFIG_DIR if set, else the source tree's config/.
std::string config_dir();

// Resolves options from explicit values (flags) over the environment over defaults.
// Throws std::invalid_argument naming the bad value (domain out of range, unknown profile).
DdsOptions resolve_dds_options(std::optional<int> domain_flag, std::optional<std::string> profile_flag);

// Path of the transport profile file for `profile` (a known name or a file path); throws
// std::invalid_argument if the name is unknown or the file does not exist.
std::string transport_profile_path(const std::string& profile);

// Path of the QoS profiles file.
std::string qos_profile_path();

// Loads qos.xml and the transport file into Fast DDS once per process (repeat calls with the same
// files are no-ops). Throws std::runtime_error if Fast DDS rejects a file.
void load_dds_profiles(const DdsOptions& options);

}  // namespace naoloop::dds
