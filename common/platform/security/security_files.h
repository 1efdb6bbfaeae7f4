// The six files a secured participant needs, and their check before Fast DDS sees them.
//
// Fast DDS reports a bad certificate or permissions file only as "could not create the
// participant" (and a line in its log); check_security_files() finds the same faults first and names
// the file and the reason: missing or unreadable, not PEM, a private key others can read, a key
// that is not the certificate's, a certificate not issued by the team's identity CA, expired or not
// yet valid, a governance or permissions document not signed by the permissions CA, permissions
// whose grant is for another subject or outside its validity.
#pragma once

#include <string>

namespace naoloop::security {

struct SecurityFiles {
  std::string identity_ca;
  std::string certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;   // signed S/MIME
  std::string permissions;  // signed S/MIME
};

// The files of identity `identity` in team directory `dir` (see team_pki.h). With `identity`
// empty, the directory's only identity; InputError naming `identity_source` if there are several
// or none, or if the named one does not exist.
SecurityFiles team_security_files(const std::string& dir, const std::string& identity,
                                  const std::string& identity_source = "--security-identity");

// Throws util::InputError(file, "", reason) for the first fault found (see above).
void check_security_files(const SecurityFiles& files);

}  // namespace naoloop::security
