// The --domain, --dds-profile, --discovery-server and --security flags every DDS process takes
// (see dds_options.h, dds_security.h).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/dds/dds_security.h"

namespace naoloop::dds {

struct DdsFlags {
  std::optional<int> domain;
  std::optional<std::string> profile;
  std::optional<std::string> discovery_server;
  std::optional<std::string> security_dir;
  std::optional<std::string> security_identity;

  void add_to(CLI::App& app) {
    app.add_option("--domain", domain, "DDS domain id (default: $NAOLOOP_DOMAIN or 0)");
    app.add_option("--dds-profile", profile,
                   "transport profile: loopback, lan, discovery-client or an XML file "
                   "(default: $NAOLOOP_DDS_PROFILE or loopback)");
    app.add_option("--discovery-server", discovery_server,
                   "discover through the Fast DDS Discovery Server at IP[:PORT] (several: ';'-separated, "
                   "position = server id; default: $NAOLOOP_DISCOVERY_SERVER, $ROS_DISCOVERY_SERVER, or "
                   "the profile's discovery)");
    app.add_option("--security", security_dir,
                   "DDS Security: the team security directory (naoloop security init; default: "
                   "$NAOLOOP_SECURITY_DIR; unset: no security)");
    app.add_option("--security-identity", security_identity,
                   "the identity in the security directory (default: $NAOLOOP_SECURITY_IDENTITY, or the "
                   "directory's only one)");
  }
  DdsOptions resolve() const {
    DdsOptions options = resolve_dds_options(domain, profile, discovery_server);
    resolve_security_options(options, security_dir, security_identity);
    return options;
  }
};

}  // namespace naoloop::dds
