// naoloop game-controller: a scripted GameController on 127.0.0.1 (team_sim/game_controller_sender.h).
//
//   naoloop game-controller --script half [--seconds S] [--port P] [--period-s X] [--team T]
// Sends RoboCupGameControlData v18 for teams T and T + 1 to 127.0.0.1:P (3838) every X s (0.5) of the
// script: the half of team_sim's half_script() (initial, ready, set, playing, a penalty of player 3
// and its return, a goal and the kick-off to the other team, finished). Prints one line per change
// of state, kicking team, penalties or score. Exit code: 0 done, 1 the kernel refused a datagram,
// 2 bad usage, 130 interrupted.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "command.h"
#include "platform/util/stop_on_signal.h"
#include "team/spl/game_control_data.h"
#include "team/team_sim/game_controller_sender.h"
#include "team/team_sim/game_script.h"
#include "team_commands.h"

namespace naoloop::cli {
namespace {

struct GameControllerOptions {
  std::string script = "half";
  double seconds = 600.0;
  int port = 3838;
  double period_s = 0.5;
  int team = team_sim::kOurTeam;
};

// What a line reports: the state, the kicking team, the penalised players of both teams, the score.
std::string summary_of(const spl::GameControlData& d) {
  std::ostringstream out;
  out << spl::gc_state_name(d.state) << " kicking " << static_cast<int>(d.kicking_team) << " score "
      << static_cast<int>(d.teams[0].score) << ":" << static_cast<int>(d.teams[1].score) << " penalised";
  bool any = false;
  for (const spl::TeamInfo& t : d.teams) {
    for (std::size_t p = 0; p < t.players.size(); ++p) {
      if (t.players[p].penalty == spl::kPenaltyNone) continue;
      out << " " << static_cast<int>(t.team_number) << "/" << p + 1;
      any = true;
    }
  }
  if (!any) out << " none";
  return out.str();
}

int run_game_controller(const GameControllerOptions& o) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  team_sim::GameControllerSenderConfig config;
  config.period_s = o.period_s;
  config.port = o.port;
  config.our_team = o.team;
  std::cout << "naoloop game-controller: script " << o.script << ", " << o.seconds
            << " s, to 127.0.0.1:" << o.port << " every " << o.period_s << " s" << std::endl;
  std::string last;
  const auto result = team_sim::send_game_script(
      team_sim::half_script(o.seconds), config, stop, [&](const spl::GameControlData& d, double time_s) {
        std::string now = summary_of(d);
        if (now == last) return;
        std::cout << std::fixed << std::setprecision(1) << std::setw(7) << time_s << " s  " << now
                  << std::endl;
        last = std::move(now);
      });
  std::cout << "naoloop game-controller: " << result.packets_sent << " packets sent, " << result.send_failures
            << " refused" << std::endl;
  if (result.interrupted) return kInterrupted;
  return result.send_failures > 0 ? kFailed : kOk;
}

}  // namespace

void add_game_controller_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<GameControllerOptions>();
  auto* cmd = app.add_subcommand("game-controller",
                                 "a scripted GameController (RoboCupGameControlData v18) on 127.0.0.1: one "
                                 "half with a penalty, a goal and the kick-offs");
  cmd->add_option("--script", o->script, "the script: half")->required()->check(CLI::IsMember({"half"}));
  cmd->add_option("--seconds", o->seconds, "length of the half (the script's times scale with it)")
      ->check(CLI::Range(10.0, 3600.0));
  cmd->add_option("--port", o->port, "UDP port on 127.0.0.1 (GameController data: 3838)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--period-s", o->period_s, "seconds of the script between packets (GameController 3: 0.5)")
      ->check(CLI::Range(0.01, 5.0));
  cmd->add_option("--team", o->team, "our team number (the opponents: team + 1)")->check(CLI::Range(1, 254));
  cmd->callback([o, &exit_code] { exit_code = run_game_controller(*o); });
}

}  // namespace naoloop::cli
