# DDS Security for the team: its PKI (OpenSSL: EC P-256 X.509, S/MIME-signed governance and
# permissions) and the check of a participant's security files. No DDS here (common/platform/dds applies it).
find_package(OpenSSL 3 REQUIRED)
naoloop_library(naoloop_security
  SOURCES openssl_util.cpp pem_files.cpp certificates.cpp smime.cpp access_rules.cpp team_pki.cpp
          security_files.cpp
  PUBLIC_LIBS naoloop_util OpenSSL::Crypto
  PRIVATE_LIBS naoloop_config)
