#include "platform/security/team_pki.h"

#include <openssl/objects.h>
#include <sys/stat.h>

#include <filesystem>

#include "platform/security/pem_files.h"
#include "platform/security/smime.h"
#include "platform/util/input_error.h"
#include "platform/util/safe_name.h"

namespace naoloop::security {
namespace {

namespace fs = std::filesystem;

void make_private_dir(const std::string& path) {
  fs::create_directories(path);
  ::chmod(path.c_str(), 0700);
}

struct Ca {
  X509Ptr certificate;
  KeyPtr key;
};

Ca load_ca(const std::string& certificate, const std::string& key) {
  return {read_certificate(certificate), read_private_key(key)};
}

void require_team(const TeamPaths& paths) {
  if (!fs::exists(paths.identity_ca())) {
    throw util::InputError(paths.dir, "",
                           "no team PKI here (no identity_ca.pem); run `naoloop security init DIR`");
  }
}

}  // namespace

void init_team(const std::string& dir, const std::string& team_name, const Validity& validity) {
  const TeamPaths paths(dir);
  if (fs::exists(paths.identity_ca())) {
    throw util::InputError(paths.identity_ca(), "",
                           "a team PKI exists here already; init would replace its CAs");
  }
  if (team_name.empty()) throw util::InputError("--team", "", "the team name must not be empty");
  fs::create_directories(dir);
  make_private_dir(dir + "/private");
  for (const auto& [unit, certificate, key] :
       {std::tuple{"identity CA", paths.identity_ca(), paths.identity_ca_key()},
        std::tuple{"permissions CA", paths.permissions_ca(), paths.permissions_ca_key()}}) {
    KeyPtr ca_key = make_ec_p256_key();
    X509Ptr ca = make_certificate({team_name, unit, team_name + " " + unit}, ca_key.get(), nullptr,
                                  ca_key.get(), validity, true);
    write_text_file(key, private_key_pem(ca_key.get()), 0600);
    write_text_file(certificate, certificate_pem(ca.get()), 0644);
  }
  write_governance(dir);
}

void add_identity(const std::string& dir, const std::string& id, Role role, const Validity& validity) {
  const TeamPaths paths(dir);
  require_team(paths);
  if (!util::is_safe_name(id)) {
    throw util::InputError("ID", "",
                           "'" + id + "' is not a safe identity name (letters, digits, '-', '_', '.')");
  }
  const Ca identity_ca = load_ca(paths.identity_ca(), paths.identity_ca_key());
  const Ca permissions_ca = load_ca(paths.permissions_ca(), paths.permissions_ca_key());
  const std::string team = subject_field(identity_ca.certificate.get(), NID_organizationName);
  make_private_dir(paths.identity_dir(id));
  KeyPtr key = make_ec_p256_key();
  X509Ptr certificate =
      make_certificate({team, std::string(role_name(role)), id}, key.get(), identity_ca.certificate.get(),
                       identity_ca.key.get(), validity, false);
  const std::string permissions = permissions_xml(id, subject_rfc2253(certificate.get()), role, validity);
  write_text_file(paths.private_key(id), private_key_pem(key.get()), 0600);
  write_text_file(paths.certificate(id), certificate_pem(certificate.get()), 0644);
  write_text_file(paths.permissions_xml(id), permissions, 0644);
  write_text_file(paths.permissions(id),
                  sign_smime(permissions, permissions_ca.certificate.get(), permissions_ca.key.get()), 0644);
}

void write_governance(const std::string& dir) {
  const TeamPaths paths(dir);
  require_team(paths);
  const Ca permissions_ca = load_ca(paths.permissions_ca(), paths.permissions_ca_key());
  const std::string governance = governance_xml();
  write_text_file(paths.governance_xml(), governance, 0644);
  write_text_file(paths.governance(),
                  sign_smime(governance, permissions_ca.certificate.get(), permissions_ca.key.get()), 0644);
}

void make_run_team(const std::string& dir, const std::vector<std::string>& robot_ids,
                   const std::string& station_id) {
  const Validity day = validity_for_days(1.0);
  init_team(dir, "naoloop", day);
  for (const auto& id : robot_ids) add_identity(dir, id, Role::kRobot, day);
  add_identity(dir, station_id, Role::kStation, day);
}

}  // namespace naoloop::security
