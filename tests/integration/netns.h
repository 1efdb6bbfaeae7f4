// Two network namespaces joined by a veth pair: a robot and a station on "two hosts" of one
// machine, for integration tests across a real (virtual) network link.
//
//   nl-<pid>-r  (robot)    veth nl-<pid>-r0  10.77.<subnet>.1/24
//   nl-<pid>-s  (station)  veth nl-<pid>-s0  10.77.<subnet>.2/24
//
// The veth pair is created directly inside the namespaces, so no interface of the host is ever
// created, changed or used; each namespace also has its own loopback. With `multicast` the veth
// and lo carry the multicast flag and 224.0.0.0/4 is routed via the veth, as on a robot network
// for DDS's multicast discovery; without, neither (the kernel still sends multicast that a socket
// addresses to the interface explicitly, so this does not make multicast impossible).
// The destructor always ends the processes still running in the namespaces and deletes them
// (which deletes the veth). Namespaces left by a test process that died are deleted by
// remove_stale_namespaces().
#pragma once

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace naoloop::netns {

struct CommandResult {
  int status = -1;     // exit status as from a shell; -1 if it did not end in time
  std::string output;  // stdout and stderr
};

// Runs argv (no shell), waits up to `timeout`.
CommandResult run_command(const std::vector<std::string>& argv,
                          std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

// Why namespaces cannot be made here (not root, no `ip`, no netns support).
struct NetnsUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LinkCounters {
  std::uint64_t rx_bytes = 0;
  std::uint64_t tx_bytes = 0;
  std::uint64_t rx_packets = 0;
  std::uint64_t tx_packets = 0;
};

class NetnsPair {
 public:
  // Throws NetnsUnavailable if the namespaces or the veth cannot be created.
  NetnsPair(int subnet, bool multicast);
  ~NetnsPair();
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;

  const std::string& robot_ns() const { return robot_ns_; }
  const std::string& station_ns() const { return station_ns_; }
  const std::string& robot_ip() const { return robot_ip_; }
  const std::string& station_ip() const { return station_ip_; }

  // argv run inside the robot's / the station's namespace (`ip netns exec NS ...`).
  std::vector<std::string> in_robot(const std::vector<std::string>& argv) const;
  std::vector<std::string> in_station(const std::vector<std::string>& argv) const;

  // The station's end of the veth: what has crossed the link so far.
  LinkCounters station_link() const;

 private:
  void tear_down() noexcept;

  std::string robot_ns_, station_ns_, robot_if_, station_if_, robot_ip_, station_ip_;
  bool robot_created_ = false;
  bool station_created_ = false;
};

// Deletes namespaces named nl-<pid>-r / nl-<pid>-s whose test process <pid> no longer runs.
void remove_stale_namespaces();

}  // namespace naoloop::netns
