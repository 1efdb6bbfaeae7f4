// The processes of a simulated match: on each robot k (1..N) exactly the software a NAO runs, each
// with its own robot id (nao-<k>), its player number k and the run's DDS domain and profile:
//   naoloop-sensing --backend lola (on the world's socket of robot k; its offsets file in
//   <lola_dir>/nao-<k>, emptied at its start), naoloop-field-features,
//   naoloop-localization, naoloop-team (claims; its team messages to the relay, the GameController's
//   return data to the match), naoloop-stability --engine preview, naoloop-behaviour.
// Every child is a util::ChildProcess: stopped with SIGINT (bounded wait, then SIGKILL) by stop() or
// the destructor. A child that ended before stop() crashed (crashed(): its name and how it ended).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/launch/service_launch.h"
#include "platform/util/child_process.h"
#include "team/spl/endpoint.h"

namespace naoloop::match_sim {

struct MatchProcessesConfig {
  int robots = 5;
  std::string lola_dir;
  std::uint64_t seed = 1;
  launch::ChildDds dds;
  spl::Endpoint relay;      // team_dest of every naoloop-team
  spl::Endpoint gc_return;  // return_port of every naoloop-team
};

class MatchProcesses {
 public:
  // Starts every process; reads each naoloop-team's ports (its first stdout line, at most 30 s).
  // Throws std::runtime_error naming a process that did not start.
  // The robots' naoloop-sensing are started later (start_sensing): once the rest is discovered,
  // so that they meet the world's sockets within their connect timeout.
  explicit MatchProcesses(const MatchProcessesConfig& config);
  ~MatchProcesses();
  MatchProcesses(const MatchProcesses&) = delete;
  MatchProcesses& operator=(const MatchProcesses&) = delete;

  void start_sensing(const MatchProcessesConfig& config);
  const std::vector<spl::Endpoint>& gc_ports() const { return gc_ports_; }
  const std::vector<spl::Endpoint>& team_ports() const { return team_ports_; }
  // The children that have ended so far ("nao-2 naoloop-localization: exited with code 1").
  std::vector<std::string> ended();
  int count() const { return static_cast<int>(children_.size()); }
  // Stops every child still running (SIGINT, 5 s, then SIGKILL); returns those that had ended.
  std::vector<std::string> stop();

 private:
  struct Child {
    std::string name;
    std::unique_ptr<util::ChildProcess> process;
  };
  void start(const std::string& name, const std::vector<std::string>& argv, bool capture_stdout = false);
  void read_team_ports(util::ChildProcess& team, int robot);

  std::vector<Child> children_;
  std::vector<spl::Endpoint> gc_ports_, team_ports_;
  bool stopped_ = false;
};

}  // namespace naoloop::match_sim
