#include "platform/security/certificates.h"

#include <openssl/bn.h>
#include <openssl/ec.h>
#include <openssl/x509v3.h>

#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "platform/util/input_error.h"

namespace naoloop::security {
namespace {

using BnPtr = std::unique_ptr<BIGNUM, OpenSslFree<BIGNUM, BN_free>>;

void add_extension(X509* certificate, X509* issuer, int nid, const char* value) {
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, issuer, certificate, nullptr, nullptr, 0);
  X509_EXTENSION* extension = X509V3_EXT_conf_nid(nullptr, &context, nid, value);
  if (extension == nullptr)
    throw std::runtime_error("X.509 extension " + std::string(value) + ": " + openssl_errors());
  X509_add_ext(certificate, extension, -1);
  X509_EXTENSION_free(extension);
}

void add_name_entry(X509_NAME* name, const char* field, const std::string& value) {
  if (value.empty()) return;
  if (X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8,
                                 reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1, 0) != 1) {
    throw std::runtime_error(std::string("X.509 name field ") + field + ": " + openssl_errors());
  }
}

std::time_t asn1_time_s(const ASN1_TIME* time) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(time, &tm) != 1) return 0;
  return ::timegm(&tm);
}

}  // namespace

Validity validity_for_days(double days) {
  const std::time_t now = std::time(nullptr);
  return {now - 60, now + static_cast<std::time_t>(days * 86400.0)};
}

std::time_t parse_utc_time(const std::string& text, const std::string& source) {
  std::tm tm{};
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  char tail = '\0';
  const int fields = std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &year, &month, &day, &hour,
                                 &minute, &second, &tail);
  if (fields < 6 || (fields == 7 && tail != 'Z') || month < 1 || month > 12 || day < 1 || day > 31 ||
      hour > 23 || minute > 59 || second > 60) {
    throw util::InputError(source, "", "'" + text + "' is not a UTC time like 2026-12-15T10:00:00Z");
  }
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  tm.tm_hour = hour;
  tm.tm_min = minute;
  tm.tm_sec = second;
  return ::timegm(&tm);
}

std::string utc_time_text(std::time_t time_s) {
  std::tm tm{};
  ::gmtime_r(&time_s, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%S", &tm);
  return buffer;
}

KeyPtr make_ec_p256_key() {
  KeyPtr key(EVP_EC_gen("P-256"));
  if (!key) throw std::runtime_error("cannot generate an EC P-256 key: " + openssl_errors());
  return key;
}

X509Ptr make_certificate(const Subject& subject, EVP_PKEY* subject_key, X509* issuer_certificate,
                         EVP_PKEY* issuer_key, const Validity& validity, bool is_ca) {
  X509Ptr certificate(X509_new());
  X509_set_version(certificate.get(), 2);  // X.509 v3
  BnPtr serial(BN_new());
  BN_rand(serial.get(), 63, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY);
  BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(certificate.get()));
  ASN1_TIME_set(X509_getm_notBefore(certificate.get()), validity.not_before_s);
  ASN1_TIME_set(X509_getm_notAfter(certificate.get()), validity.not_after_s);
  X509_NAME* name = X509_get_subject_name(certificate.get());
  add_name_entry(name, "O", subject.organisation);
  add_name_entry(name, "OU", subject.unit);
  add_name_entry(name, "CN", subject.common_name);
  X509* issuer = issuer_certificate != nullptr ? issuer_certificate : certificate.get();
  X509_set_issuer_name(certificate.get(), X509_get_subject_name(issuer));
  X509_set_pubkey(certificate.get(), subject_key);
  if (is_ca) {
    add_extension(certificate.get(), issuer, NID_basic_constraints, "critical,CA:TRUE");
    add_extension(certificate.get(), issuer, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    add_extension(certificate.get(), issuer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(certificate.get(), issuer, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  add_extension(certificate.get(), issuer, NID_subject_key_identifier, "hash");
  if (X509_sign(certificate.get(), issuer_key, EVP_sha256()) <= 0) {
    throw std::runtime_error("cannot sign the certificate of " + subject.common_name + ": " +
                             openssl_errors());
  }
  return certificate;
}

std::string subject_rfc2253(X509* certificate) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(certificate), 0,
                     XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  return bio_text(bio.get());
}

std::string subject_field(X509* certificate, int nid) {
  char buffer[256];
  const int length =
      X509_NAME_get_text_by_NID(X509_get_subject_name(certificate), nid, buffer, sizeof(buffer));
  return length > 0 ? std::string(buffer, static_cast<std::size_t>(length)) : std::string();
}

Validity certificate_validity(X509* certificate) {
  return {asn1_time_s(X509_get0_notBefore(certificate)), asn1_time_s(X509_get0_notAfter(certificate))};
}

std::optional<std::string> chain_problem(X509* certificate, X509* ca) {
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  StoreCtxPtr context(X509_STORE_CTX_new());
  if (X509_STORE_CTX_init(context.get(), store.get(), certificate, nullptr) != 1) return openssl_errors();
  // The flags Fast DDS's PKI-DH plugin verifies with.
  X509_STORE_CTX_set_flags(context.get(), X509_V_FLAG_CHECK_SS_SIGNATURE | X509_V_FLAG_POLICY_CHECK);
  if (X509_verify_cert(context.get()) == 1) return std::nullopt;
  const int error = X509_STORE_CTX_get_error(context.get());
  std::string reason = X509_verify_cert_error_string(error);
  X509* at_fault = X509_STORE_CTX_get_current_cert(context.get());
  if (at_fault == nullptr) at_fault = certificate;
  const Validity validity = certificate_validity(at_fault);
  const std::string whose = at_fault == certificate ? "" : " (of the CA " + subject_rfc2253(at_fault) + ")";
  if (error == X509_V_ERR_CERT_HAS_EXPIRED) {
    reason += whose + ": not valid after " + utc_time_text(validity.not_after_s) + " UTC";
  } else if (error == X509_V_ERR_CERT_NOT_YET_VALID) {
    reason += whose + ": not valid before " + utc_time_text(validity.not_before_s) + " UTC";
  } else if (error == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY ||
             error == X509_V_ERR_CERT_SIGNATURE_FAILURE) {
    reason += ": not issued by the CA " + subject_rfc2253(ca);
  } else {
    reason += whose;
  }
  return reason;
}

}  // namespace naoloop::security
