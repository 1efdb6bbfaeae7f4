// The --domain and --dds-profile flags every DDS process takes (see dds_options.h).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "dds/dds_options.h"

namespace naoloop::dds {

struct DdsFlags {
  std::optional<int> domain;
  std::optional<std::string> profile;
  std::optional<std::string> discovery_server;

  void add_to(CLI::App& app) {
    app.add_option("--domain", domain, "DDS domain id (default: $NAOLOOP_DOMAIN or 0)");
    app.add_option("--dds-profile", profile,
                   "transport profile: loopback, lan, discovery-client or an XML file "
                   "(default: $NAOLOOP_DDS_PROFILE or loopback)");
    app.add_option("--discovery-server", discovery_server,
                   "discover through the Fast DDS Discovery Server at IP[:PORT] (several: ';'-separated, "
                   "position = server id; default: $NAOLOOP_DISCOVERY_SERVER, $ROS_DISCOVERY_SERVER, or "
                   "the profile's discovery)");
  }
  DdsOptions resolve() const { return resolve_dds_options(domain, profile, discovery_server); }
};

}  // namespace naoloop::dds
