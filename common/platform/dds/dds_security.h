// DDS Security for a participant: the team security directory (--security DIR /
// NAOLOOP_SECURITY_DIR) and the identity in it (--security-identity ID /
// NAOLOOP_SECURITY_IDENTITY; optional when the directory holds one identity).
//
// With a directory, every participant the project creates gets the plugins of the secure profile
// (config/dds/secure.xml, profile "naoloop_secure") and the identity's files, after
// security::check_security_files() has checked them (InputError naming the file and the reason,
// exit code 2). Without one nothing changes.
#pragma once

#include <optional>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/security/security_files.h"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace naoloop::dds {

inline constexpr const char* kSecureProfile = "naoloop_secure";

// Fills options.security_dir / security_identity from the flags over the environment.
void resolve_security_options(DdsOptions& options, const std::optional<std::string>& dir_flag,
                              const std::optional<std::string>& identity_flag);

// Path of the secure profile file (config/dds/secure.xml).
std::string secure_profile_path();

// Adds the secure profile's plugins and `files` (as file:// URIs of their absolute paths) to
// `qos`. No check of the files (see apply_security_options).
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const security::SecurityFiles& files);

// With options.security_dir set: finds the identity's files, checks them and applies them to `qos`.
void apply_security_options(const DdsOptions& options, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace naoloop::dds
