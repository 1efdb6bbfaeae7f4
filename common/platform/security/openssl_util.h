// RAII owners for the OpenSSL objects this library uses, and OpenSSL's error queue as text.
#pragma once

#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <memory>
#include <string>

namespace naoloop::security {

template <typename T, void (*Free)(T*)>
struct OpenSslFree {
  void operator()(T* p) const { Free(p); }
};

inline void free_bio(BIO* bio) { BIO_free_all(bio); }

using BioPtr = std::unique_ptr<BIO, OpenSslFree<BIO, free_bio>>;
using X509Ptr = std::unique_ptr<X509, OpenSslFree<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, OpenSslFree<EVP_PKEY, EVP_PKEY_free>>;
using StorePtr = std::unique_ptr<X509_STORE, OpenSslFree<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, OpenSslFree<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, OpenSslFree<PKCS7, PKCS7_free>>;

// The messages on OpenSSL's error queue (which it empties), "; "-separated; `fallback` if none.
std::string openssl_errors(const std::string& fallback = "unknown OpenSSL error");

// A memory BIO's contents.
std::string bio_text(BIO* bio);

}  // namespace naoloop::security
