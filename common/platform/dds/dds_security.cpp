#include "platform/dds/dds_security.h"

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <mutex>

#include "platform/config/xml_text.h"
#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"

namespace naoloop::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::optional<std::string> env(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

std::string file_uri(const std::string& path) { return "file://" + std::filesystem::absolute(path).string(); }

// The plugin properties of the secure profile, read once per process.
const eprosima::fastrtps::rtps::PropertySeq& secure_profile_properties() {
  static std::once_flag once;
  static eprosima::fastrtps::rtps::PropertySeq properties;
  static std::string failure;
  std::call_once(once, [] {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos qos;
    std::string xml;
    try {
      xml = config::read_xml_file(secure_profile_path());
    } catch (const util::InputError& e) {
      failure = e.what();
      return;
    }
    if (factory->load_XML_profiles_string(xml.c_str(), xml.size()) != ReturnCode_t::RETCODE_OK ||
        factory->get_participant_qos_from_profile(kSecureProfile, qos) != ReturnCode_t::RETCODE_OK) {
      failure = "Fast DDS rejects this file, or it lacks the participant profile naoloop_secure";
      return;
    }
    properties = qos.properties().properties();
  });
  if (!failure.empty()) {
    const std::string prefix = secure_profile_path() + ": ";
    throw util::InputError(secure_profile_path(), "",
                           failure.rfind(prefix, 0) == 0 ? failure.substr(prefix.size()) : failure);
  }
  return properties;
}

}  // namespace

void resolve_security_options(DdsOptions& options, const std::optional<std::string>& dir_flag,
                              const std::optional<std::string>& identity_flag) {
  if (dir_flag) {
    options.security_dir = *dir_flag;
  } else if (auto dir = env("NAOLOOP_SECURITY_DIR")) {
    options.security_dir = *dir;
  }
  if (identity_flag) {
    options.security_identity = *identity_flag;
  } else if (auto identity = env("NAOLOOP_SECURITY_IDENTITY")) {
    options.security_identity = *identity;
  }
}

std::string secure_profile_path() { return util::config_path("dds/secure.xml"); }

void apply_security(fdds::DomainParticipantQos& qos, const security::SecurityFiles& files) {
  auto& properties = qos.properties().properties();
  for (const auto& property : secure_profile_properties()) properties.push_back(property);
  const std::pair<const char*, const std::string*> file_properties[] = {
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", &files.identity_ca},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", &files.certificate},
      {"dds.sec.auth.builtin.PKI-DH.private_key", &files.private_key},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", &files.permissions_ca},
      {"dds.sec.access.builtin.Access-Permissions.governance", &files.governance},
      {"dds.sec.access.builtin.Access-Permissions.permissions", &files.permissions},
  };
  for (const auto& [name, path] : file_properties) properties.emplace_back(name, file_uri(*path));
}

void apply_security_options(const DdsOptions& options, fdds::DomainParticipantQos& qos) {
  if (options.security_dir.empty()) return;
  // Fast DDS 2.9 authenticates participants only with its simple (multicast or initial peers)
  // discovery: a discovery client's endpoints are never matched (a secure Discovery Server came
  // with Fast DDS 2.10). Refuse at once instead of a participant that hears nothing.
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  const auto protocol = qos.wire_protocol().builtin.discovery_config.discoveryProtocol;
  if (protocol != DiscoveryProtocol_t::SIMPLE) {
    throw util::InputError("--security", "",
                           "DDS Security needs simple discovery with this Fast DDS (2.9): a Discovery "
                           "Server's clients are never matched when secured (secure Discovery Server: "
                           "Fast DDS 2.10). Use the lan profile (multicast) or a profile with initial "
                           "peers, without --discovery-server / $NAOLOOP_DISCOVERY_SERVER");
  }
  const security::SecurityFiles files =
      security::team_security_files(options.security_dir, options.security_identity);
  security::check_security_files(files);
  apply_security(qos, files);
}

}  // namespace naoloop::dds
