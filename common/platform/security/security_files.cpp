#include "platform/security/security_files.h"

#include <sys/stat.h>

#include <ctime>
#include <filesystem>
#include <regex>

#include "platform/config/xml_text.h"
#include "platform/security/certificates.h"
#include "platform/security/pem_files.h"
#include "platform/security/smime.h"
#include "platform/security/team_pki.h"
#include "platform/util/input_error.h"

namespace naoloop::security {
namespace {

namespace fs = std::filesystem;

std::string element_text(const std::string& xml, const std::string& name) {
  const std::regex pattern("<" + name + ">\\s*([^<]*?)\\s*</" + name + ">");
  std::smatch match;
  return std::regex_search(xml, match, pattern) ? match[1].str() : std::string();
}

std::string verified_document(const std::string& path, X509* permissions_ca) {
  const SmimeCheck check = verify_smime(read_text_file(path), permissions_ca);
  if (!check.content) throw util::InputError(path, "", check.problem);
  config::check_xml_text(*check.content, path + " (the signed document)");  // before Fast DDS parses it
  return *check.content;
}

}  // namespace

SecurityFiles team_security_files(const std::string& dir, const std::string& identity,
                                  const std::string& identity_source) {
  const TeamPaths paths(dir);
  if (!fs::is_directory(dir)) {
    throw util::InputError(dir, "", "no such security directory (from --security or $NAOLOOP_SECURITY_DIR)");
  }
  std::string id = identity;
  if (id.empty()) {
    std::vector<std::string> ids;
    std::error_code ignored;
    for (const auto& entry : fs::directory_iterator(paths.identities(), ignored)) {
      if (entry.is_directory()) ids.push_back(entry.path().filename().string());
    }
    if (ids.size() != 1) {
      std::string names;
      for (const auto& name : ids) names += (names.empty() ? "" : ", ") + name;
      throw util::InputError(identity_source, "",
                             ids.empty()
                                 ? "the security directory " + dir + " holds no identity (identities/)"
                                 : "the security directory " + dir + " holds several identities (" + names +
                                       "): name one with --security-identity or "
                                       "$NAOLOOP_SECURITY_IDENTITY");
    }
    id = ids.front();
  } else if (!fs::is_directory(paths.identity_dir(id))) {
    throw util::InputError(identity_source, "", "no identity '" + id + "' in " + paths.identities());
  }
  return {paths.identity_ca(),    paths.certificate(id), paths.private_key(id),
          paths.permissions_ca(), paths.governance(),    paths.permissions(id)};
}

void check_security_files(const SecurityFiles& files) {
  const X509Ptr identity_ca = read_certificate(files.identity_ca);
  if (auto problem = chain_problem(identity_ca.get(), identity_ca.get())) {
    throw util::InputError(files.identity_ca, "", "the identity CA: " + *problem);
  }
  const X509Ptr certificate = read_certificate(files.certificate);
  if (auto problem = chain_problem(certificate.get(), identity_ca.get())) {
    throw util::InputError(files.certificate, "", *problem);
  }
  struct stat key_stat {};
  if (::stat(files.private_key.c_str(), &key_stat) == 0 && (key_stat.st_mode & 0077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof(mode), "%04o", static_cast<unsigned>(key_stat.st_mode & 07777));
    throw util::InputError(
        files.private_key, "",
        std::string("the private key is readable by others (mode ") + mode + "); chmod 600 it");
  }
  const KeyPtr key = read_private_key(files.private_key);
  if (X509_check_private_key(certificate.get(), key.get()) != 1) {
    openssl_errors();  // clears the queue
    throw util::InputError(files.private_key, "", "this private key is not the one of " + files.certificate);
  }
  const X509Ptr permissions_ca = read_certificate(files.permissions_ca);
  if (auto problem = chain_problem(permissions_ca.get(), permissions_ca.get())) {
    throw util::InputError(files.permissions_ca, "", "the permissions CA: " + *problem);
  }
  const std::string governance = verified_document(files.governance, permissions_ca.get());
  if (governance.find("<domain_access_rules>") == std::string::npos) {
    throw util::InputError(files.governance, "",
                           "the signed document is not a DDS Security governance document");
  }
  const std::string permissions = verified_document(files.permissions, permissions_ca.get());
  const std::string subject = subject_rfc2253(certificate.get());
  const std::string granted = element_text(permissions, "subject_name");
  if (granted != subject) {
    throw util::InputError(
        files.permissions, "subject_name",
        "grants '" + granted + "', but the certificate " + files.certificate + " is '" + subject + "'");
  }
  const std::string not_before = element_text(permissions, "not_before");
  const std::string not_after = element_text(permissions, "not_after");
  const std::time_t now = std::time(nullptr);
  if (not_before.empty() || not_after.empty()) {
    throw util::InputError(files.permissions, "validity", "the grant has no not_before / not_after");
  }
  if (now < parse_utc_time(not_before, files.permissions)) {
    throw util::InputError(files.permissions, "validity",
                           "the grant is not valid before " + not_before + " UTC");
  }
  if (now > parse_utc_time(not_after, files.permissions)) {
    throw util::InputError(files.permissions, "validity", "the grant expired at " + not_after + " UTC");
  }
}

}  // namespace naoloop::security
