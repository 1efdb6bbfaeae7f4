// Reading and writing the PEM files of a team's PKI. Every reader throws util::InputError naming
// the file and what is wrong with it; private keys are written 0600 from the start.
#pragma once

#include <string>

#include "platform/security/openssl_util.h"

namespace naoloop::security {

// The whole file; InputError if it is missing or unreadable.
std::string read_text_file(const std::string& path);

// Writes `text` to `path` through a temporary file and a rename, with permission bits `mode`
// (0600 for private keys, 0644 otherwise). Throws std::runtime_error on failure.
void write_text_file(const std::string& path, const std::string& text, unsigned mode);

X509Ptr parse_certificate(const std::string& pem, const std::string& source);
X509Ptr read_certificate(const std::string& path);
KeyPtr read_private_key(const std::string& path);

std::string certificate_pem(X509* certificate);
std::string private_key_pem(EVP_PKEY* key);  // unencrypted PKCS#8

}  // namespace naoloop::security
