// A scripted GameController on the wire, for games on one machine: RoboCupGameControlData v18
// (spl/game_control_data.h, game_control_packet()) sent to 127.0.0.1:port, nowhere else.
//
// Packet k describes script time t_k = k period_s (the GameControllerModel advanced to t_k) and is
// sent at wall time start + t_k; a late packet goes at once and the next keeps its own slot (no
// burst). Script time follows the packet count, not the clock: the same script sends the same
// packets, in the same order, however loaded the machine. The last packet is the last t_k below the
// script's duration_s.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "platform/util/stop_signal.h"
#include "team/spl/game_control_data.h"
#include "team/team_sim/game_controller_feed.h"
#include "team/team_sim/game_script.h"

namespace naoloop::team_sim {

struct GameControllerSenderConfig {
  double period_s = 0.5;  // GameController 3: 2 Hz
  int port = 3838;        // on 127.0.0.1
  int our_team = kOurTeam;
  int message_budget = 1200;  // announced for both teams (the sender hears no team messages)
};

struct GameControllerSenderResult {
  int packets_sent = 0;
  int send_failures = 0;  // datagrams the kernel refused
  bool interrupted = false;
};

// Sends `script` until its end or `stop`; `on_packet` (may be empty) sees every packet at its
// script time as it is sent. Throws std::invalid_argument for a period outside (0, 60] s or a port
// outside 1..65535, std::runtime_error if the socket cannot be opened.
GameControllerSenderResult send_game_script(
    const GameScript& script, const GameControllerSenderConfig& config, const util::StopSignal& stop,
    const std::function<void(const spl::GameControlData&, double time_s)>& on_packet = {});

}  // namespace naoloop::team_sim
