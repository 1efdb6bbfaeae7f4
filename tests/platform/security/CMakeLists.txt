# The team PKI: chains, expiry, key modes, S/MIME signatures (OpenSSL only, no DDS).
naoloop_test(security_tests
  SOURCES pki_test.cpp
  LIBS naoloop_security
  LABELS unit security)

# Secured participants with a real robot process: who hears what, who may set offsets, expiry.
naoloop_test(security_dds_integration_tests
  SOURCES secure_dds_test.cpp
  LIBS naoloop_dds naoloop_security naoloop_wire naoloop_util
  LABELS integration dds security)
add_dependencies(security_dds_integration_tests naoloop naoloop-sensing)

# The main job with security on (real processes).
naoloop_test(security_demo_integration_tests
  SOURCES secure_demo_test.cpp
  LIBS naoloop_util nlohmann_json::nlohmann_json
  LABELS integration security)
add_dependencies(security_demo_integration_tests naoloop naoloop-sensing naoloop-marker-detection
                 naoloop-calibration-solver)
