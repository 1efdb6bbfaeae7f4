// Typed launch specifications: one struct per process the naoloop commands start (the services and
// the naoloop subcommands run as children), holding the options a command sets, and argv() giving
// its command line. A service's flags are spelled once on the command side, here; an option left at
// its empty value is not passed, so the service's own default applies.
//
//   launch::SensingLaunch sensing;
//   sensing.robot = "nao-1";
//   sensing.backend = "physics";
//   sensing.dds = launch::ChildDds::from(dds_options);
//   util::ChildProcess child(sensing.argv(launch::executable_dir()), false);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "platform/dds/dds_options.h"

namespace naoloop::launch {

// The DDS flags that put a child on this process's domain: --domain, --dds-profile,
// --discovery-server (when set), and --security DIR --security-identity ID (when security_dir is set).
struct ChildDds {
  int domain_id = 0;
  std::string profile = "loopback";
  std::string discovery_server;
  std::string security_dir;  // empty: no security
  std::string security_identity;

  // Domain, profile and discovery server of `options`; no security (set it for the children that use it).
  static ChildDds from(const dds::DdsOptions& options);
  // The same with `identity` of options.security_dir.
  ChildDds secured(const std::string& dir, const std::string& identity) const;
  std::vector<std::string> argv() const;
};

// naoloop-sensing (services/robot/sensing).
struct SensingLaunch {
  std::string robot;
  std::string backend;  // sim (the service's default when empty), physics, lola
  std::optional<std::uint64_t> seed;
  std::string hidden_file;  // sim: the hidden parameters from this file instead of the seed
  std::string truth_out;
  std::string config_dir;
  std::string image_width;  // pixels, as text ("640")
  std::string image_height;
  std::optional<double> backlash_deg;
  std::string clock;  // physics: realtime or lockstep
  std::optional<double> rate_hz;
  std::optional<double> duration_s;
  std::string loop_stats_out;
  std::optional<double> floor_pitch_deg;
  std::string lola_socket;
  int rt_priority = 0;  // 0: not passed
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// naoloop-marker-detection (services/calibration/marker_detection).
struct MarkerDetectionLaunch {
  std::string robot;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// naoloop-calibration-solver (services/calibration/calibration_solver).
struct CalibrationSolverLaunch {
  std::string station_dir;
  std::string station_id;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// naoloop-stability (services/motion/stability_control).
struct StabilityLaunch {
  std::string robot;
  std::string engine;  // empty: the service's default
  std::string controller;
  std::optional<double> rate_hz;
  int rt_priority = 0;  // 0: not passed
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// naoloop-team (services/team/team_coordination); `program` replaces bin/naoloop-team when set.
struct TeamLaunch {
  std::string program;
  std::string robot;
  int player = 1;
  int team = 1;
  std::string method;  // team::method_name()
  std::string bind;
  int gc_port = 0;  // 0: a free port, reported on the first stdout line
  int team_port = 0;
  int return_port = 0;
  std::string team_dest;  // "IP:PORT"
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// naoloop-field-features (services/localization/feature_detection).
struct FieldFeaturesLaunch {
  std::string robot;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// naoloop-localization (services/localization/self_localization).
struct LocalizationLaunch {
  std::string robot;
  int player = 1;
  std::optional<std::uint64_t> seed;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// naoloop-behaviour (services/behaviour/behaviour_control).
struct BehaviourLaunch {
  std::string robot;
  bool no_kick = false;
  std::optional<double> pose_timeout_s;
  std::optional<double> decision_timeout_s;
  std::optional<double> game_timeout_s;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// `naoloop fake-lola` (services/robot/sensing/fake_lola.h).
struct FakeLolaLaunch {
  std::string socket;
  bool sim = false;
  std::string robot;
  std::string body_id;
  std::optional<std::uint64_t> seed;
  std::string truth_out;
  std::string image_width;
  std::string image_height;
  std::optional<double> backlash_deg;
  std::string stats_out;
  std::string record_out;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// `naoloop record -o FILE` of every topic.
struct RecordLaunch {
  std::string file;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

// `naoloop raw-echo` (the raw round trip's answering side).
struct RawEchoLaunch {
  std::string robot;
  int rt_priority = 0;
  ChildDds dds;

  std::vector<std::string> argv(const std::string& bin) const;
};

}  // namespace naoloop::launch
