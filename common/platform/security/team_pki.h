// A team's PKI in one directory, as `naoloop security` writes it and every secured process reads it:
//
//   DIR/identity_ca.pem          identity CA (authenticates participants: Fast DDS PKI-DH)
//   DIR/permissions_ca.pem       permissions CA (signs governance and permissions documents)
//   DIR/private/*_ca_key.pem     the two CA keys (0600, directory 0700): stay on the station
//   DIR/governance.xml, .p7s     the domain's protection rules; .p7s is the signed S/MIME file
//   DIR/identities/ID/           one participant identity (a robot or a station):
//       cert.pem, key.pem (0600), permissions.xml, permissions.p7s (signed S/MIME)
//
// A robot needs DIR without private/ and with only its own identities/ID. Subjects are
// O=<team>, OU=robot|station, CN=<ID>; the team name is the identity CA's O.
#pragma once

#include <string>
#include <vector>

#include "platform/security/access_rules.h"
#include "platform/security/certificates.h"

namespace naoloop::security {

struct TeamPaths {
  explicit TeamPaths(std::string directory) : dir(std::move(directory)) {}
  std::string dir;
  std::string identity_ca() const { return dir + "/identity_ca.pem"; }
  std::string permissions_ca() const { return dir + "/permissions_ca.pem"; }
  std::string identity_ca_key() const { return dir + "/private/identity_ca_key.pem"; }
  std::string permissions_ca_key() const { return dir + "/private/permissions_ca_key.pem"; }
  std::string governance_xml() const { return dir + "/governance.xml"; }
  std::string governance() const { return dir + "/governance.p7s"; }
  std::string identities() const { return dir + "/identities"; }
  std::string identity_dir(const std::string& id) const { return identities() + "/" + id; }
  std::string certificate(const std::string& id) const { return identity_dir(id) + "/cert.pem"; }
  std::string private_key(const std::string& id) const { return identity_dir(id) + "/key.pem"; }
  std::string permissions_xml(const std::string& id) const { return identity_dir(id) + "/permissions.xml"; }
  std::string permissions(const std::string& id) const { return identity_dir(id) + "/permissions.p7s"; }
};

// Creates DIR with the two CAs (InputError if DIR already has an identity CA) and signs the
// governance document.
void init_team(const std::string& dir, const std::string& team_name, const Validity& validity);

// Issues identity `id` of `role`: certificate signed by the identity CA, private key (0600) and the
// permissions document signed by the permissions CA, valid during `validity` (which may lie in the
// past: tests need expired identities). Replaces an existing identity of that id.
void add_identity(const std::string& dir, const std::string& id, Role role, const Validity& validity);

// Writes governance.xml from access_rules.h and signs it as governance.p7s.
void write_governance(const std::string& dir);

// A team PKI for one run (naoloop demo --secure, tests): init_team plus a robot identity per id and
// one station identity, all valid for a day.
void make_run_team(const std::string& dir, const std::vector<std::string>& robot_ids,
                   const std::string& station_id);

}  // namespace naoloop::security
