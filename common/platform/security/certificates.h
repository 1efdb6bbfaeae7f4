// X.509 certificates of the team's PKI: EC P-256 keys, ECDSA-SHA256 signatures (what Fast DDS's
// PKI-DH plugin accepts), validity in UTC seconds.
//
// A CA certificate is self-signed, basicConstraints CA:TRUE, keyUsage keyCertSign, cRLSign and
// digitalSignature (the permissions CA also signs the S/MIME governance and permissions documents,
// and OpenSSL's S/MIME check wants digitalSignature on the signer). A participant certificate is
// signed by the identity CA, CA:FALSE, keyUsage digitalSignature and keyAgreement.
#pragma once

#include <ctime>
#include <optional>
#include <string>

#include "platform/security/openssl_util.h"

namespace naoloop::security {

struct Validity {
  std::time_t not_before_s = 0;  // UTC, seconds since 1970
  std::time_t not_after_s = 0;
};

// From a minute ago (clocks of a team's machines differ a little) for `days` days.
Validity validity_for_days(double days);

// "2026-12-15T10:00:00Z" (the Z optional) as UTC seconds; InputError naming `source` otherwise.
std::time_t parse_utc_time(const std::string& text, const std::string& source);
// The format of the permissions document's validity: "2026-12-15T10:00:00" (UTC).
std::string utc_time_text(std::time_t time_s);

struct Subject {
  std::string organisation;  // O: the team
  std::string unit;          // OU: "identity CA", "permissions CA", "robot" or "station"
  std::string common_name;   // CN: the CA's name or the participant's id
};

KeyPtr make_ec_p256_key();

// A certificate for `subject_key`, signed by `issuer_key` (issuer_certificate null: self-signed).
X509Ptr make_certificate(const Subject& subject, EVP_PKEY* subject_key, X509* issuer_certificate,
                         EVP_PKEY* issuer_key, const Validity& validity, bool is_ca);

// The subject in RFC 2253 form, exactly as Fast DDS prints it to match permission grants
// (e.g. "CN=nao-7,OU=robot,O=naoloop").
std::string subject_rfc2253(X509* certificate);
// One attribute of the subject ("CN", "OU", "O"); empty if absent.
std::string subject_field(X509* certificate, int nid);

// nullopt if `certificate` chains to `ca` and both are valid now; otherwise the reason in words
// ("certificate has expired (not after 2026-01-01T00:00:00 UTC)", "unable to get local issuer
// certificate", ...).
std::optional<std::string> chain_problem(X509* certificate, X509* ca);

// The certificate's own validity as UTC seconds.
Validity certificate_validity(X509* certificate);

}  // namespace naoloop::security
