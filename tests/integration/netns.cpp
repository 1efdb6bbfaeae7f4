#include "integration/netns.h"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "platform/util/child_process.h"

namespace naoloop::netns {
namespace {

using namespace std::chrono_literals;

std::string joined(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + a;
  return out;
}

// The `ip` tool of iproute2 (ChildProcess does not search PATH); "ip" if it is nowhere.
const std::string& ip_tool() {
  static const std::string path = [] {
    std::string dirs = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
    dirs += ":/usr/sbin:/sbin:/usr/bin:/bin";
    std::istringstream in(dirs);
    for (std::string dir; std::getline(in, dir, ':');) {
      if (!dir.empty() && ::access((dir + "/ip").c_str(), X_OK) == 0) return dir + "/ip";
    }
    return std::string("ip");
  }();
  return path;
}

// Runs an `ip` command that must succeed; NetnsUnavailable with its output otherwise.
void ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {ip_tool()};
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandResult result = run_command(argv);
  if (result.status != 0) {
    throw NetnsUnavailable("'" + joined(argv) + "' failed (status " + std::to_string(result.status) +
                           "): " + result.output);
  }
}

std::vector<pid_t> pids_in(const std::string& ns) {
  std::vector<pid_t> pids;
  std::istringstream in(run_command({ip_tool(), "netns", "pids", ns}).output);
  for (long pid = 0; in >> pid;) {
    if (pid > 1 && pid != ::getpid()) pids.push_back(static_cast<pid_t>(pid));
  }
  return pids;
}

// Ends what still runs in `ns` (only processes a test started there), SIGTERM then SIGKILL.
void end_processes_in(const std::string& ns) {
  for (int round = 0; round < 2; ++round) {
    const auto pids = pids_in(ns);
    if (pids.empty()) return;
    for (pid_t pid : pids) ::kill(pid, round == 0 ? SIGTERM : SIGKILL);
    for (int i = 0; i < 30 && !pids_in(ns).empty(); ++i) std::this_thread::sleep_for(100ms);
  }
}

void delete_namespace(const std::string& ns) {
  end_processes_in(ns);
  run_command({ip_tool(), "netns", "delete", ns});
}

}  // namespace

CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
  // sh puts stderr on the same pipe; "$@" keeps the arguments as they are.
  std::vector<std::string> wrapped = {"/bin/sh", "-c", "exec \"$@\" 2>&1", "sh"};
  wrapped.insert(wrapped.end(), argv.begin(), argv.end());
  CommandResult result;
  try {
    util::ChildProcess child(wrapped);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      auto line = child.read_line(std::max(left, std::chrono::milliseconds(1)));
      if (!line) break;
      result.output += *line + "\n";
    }
    const auto status = child.wait(1000ms);
    result.status = status ? *status : -1;
  } catch (const std::exception& e) {
    result.output += e.what();
  }
  return result;
}

NetnsPair::NetnsPair(int subnet, bool multicast) {
  if (::geteuid() != 0) {
    throw NetnsUnavailable("network namespaces need root (running as uid " + std::to_string(::geteuid()) +
                           ")");
  }
  if (subnet < 0 || subnet > 255) throw std::invalid_argument("subnet 10.77.N.0/24 needs N in 0..255");
  const std::string base = "nl-" + std::to_string(::getpid());
  robot_ns_ = base + "-r";
  station_ns_ = base + "-s";
  robot_if_ = base + "-r0";  // at most 15 characters: nl-<7 digits>-r0
  station_if_ = base + "-s0";
  robot_ip_ = "10.77." + std::to_string(subnet) + ".1";
  station_ip_ = "10.77." + std::to_string(subnet) + ".2";
  try {
    ip({"netns", "add", robot_ns_});
    robot_created_ = true;
    ip({"netns", "add", station_ns_});
    station_created_ = true;
    // Both ends are born inside their namespaces: the host's own interfaces stay untouched.
    ip({"link", "add", robot_if_, "netns", robot_ns_, "type", "veth", "peer", "name", station_if_, "netns",
        station_ns_});
    struct Side {
      const std::string& ns;
      const std::string& dev;
      const std::string& address;
    };
    for (const Side& side :
         {Side{robot_ns_, robot_if_, robot_ip_}, Side{station_ns_, station_if_, station_ip_}}) {
      ip({"-n", side.ns, "addr", "add", side.address + "/24", "dev", side.dev});
      ip({"-n", side.ns, "link", "set", "dev", "lo", "up"});
      const std::string on_off = multicast ? "on" : "off";
      ip({"-n", side.ns, "link", "set", "dev", "lo", "multicast", on_off});
      ip({"-n", side.ns, "link", "set", "dev", side.dev, "multicast", on_off});
      ip({"-n", side.ns, "link", "set", "dev", side.dev, "up"});
      if (multicast) ip({"-n", side.ns, "route", "add", "224.0.0.0/4", "dev", side.dev});
    }
    // The veth must be up (carrier) before any DDS process starts: Fast DDS takes its host id
    // from the addresses of the interfaces that are running.
    for (int i = 0; i < 50; ++i) {
      const auto out =
          run_command({ip_tool(), "-n", station_ns_, "-br", "link", "show", "dev", station_if_}).output;
      if (out.find("LOWER_UP") != std::string::npos) return;
      std::this_thread::sleep_for(100ms);
    }
    throw NetnsUnavailable("the veth " + station_if_ + " did not come up");
  } catch (...) {
    tear_down();
    throw;
  }
}

NetnsPair::~NetnsPair() { tear_down(); }

void NetnsPair::tear_down() noexcept {
  try {
    if (robot_created_) delete_namespace(robot_ns_);
    if (station_created_) delete_namespace(station_ns_);
  } catch (...) {
  }
  robot_created_ = station_created_ = false;
}

std::vector<std::string> NetnsPair::in_robot(const std::vector<std::string>& argv) const {
  std::vector<std::string> out = {ip_tool(), "netns", "exec", robot_ns_};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

std::vector<std::string> NetnsPair::in_station(const std::vector<std::string>& argv) const {
  std::vector<std::string> out = {ip_tool(), "netns", "exec", station_ns_};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

LinkCounters NetnsPair::station_link() const {
  const CommandResult result =
      run_command({ip_tool(), "-n", station_ns_, "-j", "-s", "link", "show", "dev", station_if_});
  LinkCounters counters;
  if (result.status != 0) return counters;
  const auto doc = nlohmann::json::parse(result.output, nullptr, false);
  if (!doc.is_array() || doc.empty() || !doc[0].contains("stats64")) return counters;
  const auto& stats = doc[0]["stats64"];
  counters.rx_bytes = stats["rx"]["bytes"].get<std::uint64_t>();
  counters.rx_packets = stats["rx"]["packets"].get<std::uint64_t>();
  counters.tx_bytes = stats["tx"]["bytes"].get<std::uint64_t>();
  counters.tx_packets = stats["tx"]["packets"].get<std::uint64_t>();
  return counters;
}

void remove_stale_namespaces() {
  const std::regex ours(R"(^nl-(\d+)-[rs]\b)");
  std::istringstream in(run_command({ip_tool(), "netns", "list"}).output);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, ours)) continue;
    if (std::filesystem::exists("/proc/" + m[1].str())) continue;  // its test still runs
    delete_namespace(line.substr(0, line.find(' ')));
  }
}

}  // namespace naoloop::netns
