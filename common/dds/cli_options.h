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

  void add_to(CLI::App& app) {
    app.add_option("--domain", domain, "DDS domain id (default: $NAOLOOP_DOMAIN or 0)");
    app.add_option("--dds-profile", profile,
                   "transport profile: loopback, lan, discovery-client or an XML file "
                   "(default: $NAOLOOP_DDS_PROFILE or loopback)");
  }
  DdsOptions resolve() const { return resolve_dds_options(domain, profile); }
};

}  // namespace naoloop::dds
