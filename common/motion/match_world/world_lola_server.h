// The match world's LoLA side: one Unix socket per robot, each carrying that robot's frames exactly as
// a NAO V6's LoLA does (common/robot_io/lola; the socket code is fakes::LolaPort, as `naoloop
// fake-lola`'s), the world stepped in lockstep with the robots' answers. No DDS.
//
// Sockets: lola_dir/robot<k>.sock for robot k = 1..N; robot k's RobotConfig body id is body_id(k),
// its head id head_id(k).
// Per cycle (the world at cycle c):
//   1. a robot not connected is accepted if its client is waiting (no wait);
//   2. every connected robot is sent its sensor frame of cycle c (exactly one per cycle), but for a
//      robot that has not read its frames before (its socket's buffer half full): its frame is
//      skipped, and the cycle counts as missed once the robot has answered (no robot holds up the
//      others' frames; one still starting up is not yet counted, as its cycles before its first answer);
//   3. the world waits until every one of them has answered, each at most answer_timeout_cycles x
//      12 ms of wall time from the sends: a robot without an answer by then missed the cycle (counted,
//      from its first answer on; fakes::FakeLolaCounts); the answers become the robots' commands;
//   4. the world steps one cycle (then after_cycle, if set); with real_time, no faster than one cycle
//      per cycle_s / pace of wall time.
// A robot that is not connected holds its last command (at first: standing, stiff); one that
// disconnects is waited for again on its socket. Every wait is bounded; the stop signal is checked every
// cycle and in every wait for the robots to connect.
// Same seed and the same answers at the same cycles give the same world (the lockstep does not depend
// on wall time unless an answer is late).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "motion/match_world/match_world.h"
#include "platform/util/stop_signal.h"
#include "robot_io/fakes/lola_port.h"

namespace naoloop::match_world {

struct WorldServerConfig {
  std::string lola_dir;           // must exist; the sockets are made (and removed) in it
  std::uint64_t cycles = 0;       // world cycles to run; 0: until the stop signal
  int answer_timeout_cycles = 4;  // 1..1000
  bool real_time = false;         // pace the cycles at the world's cycle_s
  double pace = 1.0;  // with real_time: at most this many times real time (0.5: half speed), 0.01..1
  double wait_for_robots_s = 0.0;           // before cycle 0: wait this long for every robot to connect
  std::uint64_t progress_every_cycles = 0;  // a progress line every so many cycles (0: none)
  std::string stats_out;                    // JSON of the run and each robot's counts at the end
  // Called after every step (the world at its new cycle), on the serving thread: the caller's own
  // per-cycle work (a DDS adapter publishing the cameras, a judge). The lockstep waits for it.
  std::function<void(const MatchWorld&)> after_cycle;
};

struct WorldServerResult {
  std::uint64_t cycles = 0;  // world cycles stepped
  double simulated_s = 0.0;
  double wall_s = 0.0;  // from cycle 0 (after the wait for the robots) to the end
  std::vector<fakes::FakeLolaCounts> robots;
};

std::string socket_path(const std::string& lola_dir, int robot);  // robot 1..N
std::string body_id(int robot);                                   // "P000000000000000SIM1" for robot 1
std::string head_id(int robot);                                   // "P00000000000000SIMH1" for robot 1

// Throws util::InputError naming the field: no such directory, a socket path too long for a Unix
// socket, a timeout or a pace out of range.
void validate(const WorldServerConfig& config, int robots);

// Serves until config.cycles or the stop signal; progress and the summary go to `out`.
WorldServerResult serve_match_world(const WorldServerConfig& config, MatchWorld& world,
                                    const util::StopSignal& stop, std::ostream& out);

}  // namespace naoloop::match_world
