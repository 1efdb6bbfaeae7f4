// S/MIME signing of the governance and permissions documents, as Fast DDS's Access-Permissions
// plugin reads them: `openssl smime -sign -text` output, i.e. multipart/signed with the document as
// a text/plain part and a detached PKCS#7 signature that carries the signer's certificate. Fast DDS
// verifies it with SMIME_read_PKCS7 and PKCS7_verify(..., PKCS7_TEXT) against the permissions CA;
// verify_smime() does the same.
#pragma once

#include <optional>
#include <string>

#include "platform/security/openssl_util.h"

namespace naoloop::security {

// The S/MIME text of `document` signed by `signer` (its certificate and private key).
std::string sign_smime(const std::string& document, X509* signer, EVP_PKEY* signer_key);

struct SmimeCheck {
  std::optional<std::string> content;  // the signed document, if the signature verifies
  std::string problem;                 // otherwise why not
};

// Verifies `smime` against `ca` (signature, signer chain, validity now) and returns the document.
SmimeCheck verify_smime(const std::string& smime, X509* ca);

}  // namespace naoloop::security
