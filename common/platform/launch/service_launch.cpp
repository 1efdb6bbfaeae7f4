#include "platform/launch/service_launch.h"

namespace naoloop::launch {
namespace {

// Appends "--flag value" when the value is set.
class Args {
 public:
  explicit Args(std::string program) : argv_{std::move(program)} {}
  Args& add(const char* flag, const std::string& value) {
    if (!value.empty()) argv_.insert(argv_.end(), {flag, value});
    return *this;
  }
  Args& add(const char* flag, const std::optional<double>& value) {
    if (value) argv_.insert(argv_.end(), {flag, std::to_string(*value)});
    return *this;
  }
  Args& add(const char* flag, const std::optional<std::uint64_t>& value) {
    if (value) argv_.insert(argv_.end(), {flag, std::to_string(*value)});
    return *this;
  }
  Args& add_number(const char* flag, int value) {
    argv_.insert(argv_.end(), {flag, std::to_string(value)});
    return *this;
  }
  Args& word(const char* subcommand) {
    argv_.emplace_back(subcommand);
    return *this;
  }
  Args& add_flag(const char* flag, bool on) {
    if (on) argv_.emplace_back(flag);
    return *this;
  }
  Args& add_priority(int rt_priority) {
    if (rt_priority > 0) add_number("--rt-priority", rt_priority);
    return *this;
  }
  std::vector<std::string> with(const ChildDds& dds) {
    const auto flags = dds.argv();
    argv_.insert(argv_.end(), flags.begin(), flags.end());
    return std::move(argv_);
  }

 private:
  std::vector<std::string> argv_;
};

}  // namespace

ChildDds ChildDds::from(const dds::DdsOptions& options) {
  ChildDds dds;
  dds.domain_id = options.domain_id;
  dds.profile = options.profile;
  dds.discovery_server = options.discovery_server;
  return dds;
}

ChildDds ChildDds::secured(const std::string& dir, const std::string& identity) const {
  ChildDds dds = *this;
  dds.security_dir = dir;
  dds.security_identity = identity;
  return dds;
}

std::vector<std::string> ChildDds::argv() const {
  std::vector<std::string> args = {"--domain", std::to_string(domain_id), "--dds-profile", profile};
  if (!discovery_server.empty()) args.insert(args.end(), {"--discovery-server", discovery_server});
  if (!security_dir.empty()) {
    args.insert(args.end(), {"--security", security_dir, "--security-identity", security_identity});
  }
  return args;
}

std::vector<std::string> SensingLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop-sensing")
      .add("--robot", robot)
      .add("--backend", backend)
      .add("--lola-socket", lola_socket)
      .add("--clock", clock)
      .add("--rate-hz", rate_hz)
      .add("--seed", seed)
      .add("--hidden", hidden_file)
      .add("--duration-s", duration_s)
      .add("--truth-out", truth_out)
      .add("--config-dir", config_dir)
      .add("--image-width", image_width)
      .add("--image-height", image_height)
      .add("--backlash-deg", backlash_deg)
      .add("--loop-stats-out", loop_stats_out)
      .add("--floor-pitch-deg", floor_pitch_deg)
      .add_priority(rt_priority)
      .with(dds);
}

std::vector<std::string> MarkerDetectionLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop-marker-detection").add("--robot", robot).with(dds);
}

std::vector<std::string> CalibrationSolverLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop-calibration-solver")
      .add("--station-dir", station_dir)
      .add("--station-id", station_id)
      .with(dds);
}

std::vector<std::string> StabilityLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop-stability")
      .add("--robot", robot)
      .add("--engine", engine)
      .add("--controller", controller)
      .add("--rate-hz", rate_hz)
      .add_priority(rt_priority)
      .with(dds);
}

std::vector<std::string> FieldFeaturesLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop-field-features").add("--robot", robot).with(dds);
}

std::vector<std::string> LocalizationLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop-localization")
      .add("--robot", robot)
      .add_number("--player", player)
      .add("--seed", seed)
      .with(dds);
}

std::vector<std::string> BehaviourLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop-behaviour")
      .add("--robot", robot)
      .add_flag("--no-kick", no_kick)
      .add("--pose-timeout-s", pose_timeout_s)
      .add("--decision-timeout-s", decision_timeout_s)
      .add("--game-timeout-s", game_timeout_s)
      .with(dds);
}

std::vector<std::string> TeamLaunch::argv(const std::string& bin) const {
  return Args(program.empty() ? bin + "/naoloop-team" : program)
      .add("--robot", robot)
      .add_number("--player", player)
      .add_number("--team", team)
      .add("--method", method)
      .add("--bind", bind)
      .add_number("--gc-port", gc_port)
      .add_number("--team-port", team_port)
      .add_number("--return-port", return_port)
      .add("--team-dest", team_dest)
      .with(dds);
}

std::vector<std::string> FakeLolaLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop")
      .word("fake-lola")
      .add("--socket", socket)
      .add_flag("--sim", sim)
      .add("--robot", robot)
      .add("--body-id", body_id)
      .add("--seed", seed)
      .add("--truth-out", truth_out)
      .add("--image-width", image_width)
      .add("--image-height", image_height)
      .add("--backlash-deg", backlash_deg)
      .add("--stats-out", stats_out)
      .add("--record-out", record_out)
      .with(dds);
}

std::vector<std::string> RecordLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop").word("record").add("-o", file).with(dds);
}

std::vector<std::string> RawEchoLaunch::argv(const std::string& bin) const {
  return Args(bin + "/naoloop")
      .word("raw-echo")
      .add("--robot", robot)
      .add_number("--rt-priority", rt_priority)
      .with(dds);
}

}  // namespace naoloop::launch
