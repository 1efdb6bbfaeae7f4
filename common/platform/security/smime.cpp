#include "platform/security/smime.h"

#include <stdexcept>

namespace naoloop::security {

std::string sign_smime(const std::string& document, X509* signer, EVP_PKEY* signer_key) {
  // As `openssl smime -sign -text`: detached, text (a text/plain MIME header, CRLF line ends),
  // streamed (the digest is computed while the multipart is written).
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  BioPtr in(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())));
  Pkcs7Ptr p7(PKCS7_sign(signer, signer_key, nullptr, in.get(), flags));
  if (!p7) throw std::runtime_error("cannot sign a document: " + openssl_errors());
  BioPtr out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1) {
    throw std::runtime_error("cannot write the S/MIME document: " + openssl_errors());
  }
  return bio_text(out.get());
}

SmimeCheck verify_smime(const std::string& smime, X509* ca) {
  SmimeCheck check;
  BioPtr in(BIO_new_mem_buf(smime.data(), static_cast<int>(smime.size())));
  BIO* signed_data = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &signed_data));
  BioPtr signed_data_owner(signed_data);
  if (!p7) {
    check.problem = "not an S/MIME signed document (" + openssl_errors() + ")";
    return check;
  }
  if (signed_data == nullptr) {
    check.problem = "the S/MIME document has no signed text part (not detached)";
    return check;
  }
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), signed_data, out.get(), PKCS7_TEXT) != 1) {
    check.problem = "the signature does not verify against the permissions CA (" + openssl_errors() + ")";
    return check;
  }
  check.content = bio_text(out.get());
  return check;
}

}  // namespace naoloop::security
