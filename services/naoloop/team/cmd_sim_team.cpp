// naoloop sim-team: five naoloop-team processes over DDS in the team simulation (sim_team_run.h).
//
//   naoloop sim-team [--scenario game|kickoff] [--seconds S] [--loss PERCENT] [--delay-cycles N]
//                    [--method claims|posts_roles|auction] [--seed N] [--no-opponents]
//                    [--budget-per-minute M] [--json OUT] [--plots DIR]
// Prints the synchronisation figures; --json writes them (OUT "-": stdout), --plots the formation
// in ready and playing. Exit code: 0 done, 1 a robot failed or missed its decisions, 2 bad usage.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_on_signal.h"
#include "team/team_coordination/sim_team_report.h"
#include "team/team_coordination/sim_team_run.h"
#include "team_commands.h"

namespace naoloop::cli {
namespace {

struct SimTeamCliOptions {
  team_coordination::SimTeamOptions run;
  std::string method = "posts_roles";
  std::string scenario = "game";
  bool no_opponents = false;
  std::string json_out;
  std::string plots_dir;
  dds::DdsFlags dds;
};

void write_json(const std::string& out, const nlohmann::json& j) {
  if (out == "-") {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::ofstream file(out);
  if (!file) throw util::InputError("--json", "", "cannot write " + out);
  file << j.dump(2) << "\n";
}

int run_sim_team_command(SimTeamCliOptions& o) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  if (!team::method_from_name(o.method, &o.run.method))
    throw util::InputError("--method", "", "unknown method " + o.method);
  o.run.opponents = !o.no_opponents;
  o.run.scenario = o.scenario == "kickoff" ? team_coordination::SimTeamScenario::kKickoff
                                           : team_coordination::SimTeamScenario::kGame;
  o.run.dds = o.dds.resolve();
  team_coordination::SimTeamResult r;
  try {
    r = team_coordination::run_sim_team(o.run, stop);
  } catch (const team_coordination::SimTeamInterrupted& e) {
    std::cerr << "naoloop sim-team: " << e.what() << "\n";
    return kInterrupted;
  }
  const auto& m = r.metrics;
  std::ostream& out = o.json_out == "-" ? std::cerr : std::cout;
  out << std::fixed << std::setprecision(3) << "sim-team " << o.method << " loss " << o.run.loss_percent
      << " % seed " << o.run.seed << ": " << r.cycles << " cycles in " << r.run_time_s << " s (setup "
      << r.setup_time_s << " s)\n"
      << "  sync_rate " << m.sync_rate << "  flicker_per_min " << m.flicker_per_min << "  no_leader "
      << m.cycles_without_leader << "  two_leaders " << m.cycles_two_leaders << "  two_keepers "
      << m.cycles_two_keepers << "\n"
      << "  leader_time_to_ball_s " << m.leader_time_to_ball_s << "  budget_used " << m.budget_used << " ("
      << m.messages_sent << " of " << m.message_budget << ", " << r.over_budget << " over)  missed_decisions "
      << r.missed_decisions << "\n"
      << "  playing: palang in " << r.palang_cycles << " cycles, " << r.leader_players
      << " players were Leader\n";
  if (!o.json_out.empty()) write_json(o.json_out, team_coordination::sim_team_json(o.run, r));
  if (!o.plots_dir.empty()) {
    for (const auto& path : team_coordination::write_formation_plots(r, o.plots_dir, ""))
      out << "  wrote " << path << "\n";
  }
  return r.missed_decisions == 0 && r.hash_mismatches == 0 ? kOk : kFailed;
}

}  // namespace

void add_sim_team_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimTeamCliOptions>();
  auto* cmd = app.add_subcommand("sim-team", "five naoloop-team processes over DDS in the team simulation");
  cmd->add_option("--seconds", o->run.seconds, "simulated seconds")->check(CLI::Range(5.0, 3600.0));
  cmd->add_option("--loss", o->run.loss_percent, "team message loss per receiver, percent")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--delay-cycles", o->run.delay_cycles, "extra team cycles of delay")
      ->check(CLI::Range(0, 50));
  cmd->add_option("--method", o->method, "assignment method (claims: the loss-tolerant protocol)")
      ->check(CLI::IsMember({"claims", "posts_roles", "auction"}));
  cmd->add_option("--scenario", o->scenario,
                  "game: team_sim's default script (kick-offs for both teams, a fall, penalties); kickoff: "
                  "playing on our kick-off from 27 s to the end")
      ->check(CLI::IsMember({"game", "kickoff"}));
  cmd->add_option("--seed", o->run.seed, "seed of the world and the channel");
  cmd->add_flag("--no-opponents", o->no_opponents, "without the five opponents");
  cmd->add_option("--budget-per-minute", o->run.budget_per_minute, "team messages per simulated minute")
      ->check(CLI::Range(0.0, 6000.0));
  cmd->add_option("--team", o->run.team, "our team number")->check(CLI::Range(1, 253));
  cmd->add_option("--decision-timeout-s", o->run.decision_timeout_s, "wait at most this long per cycle")
      ->check(CLI::Range(0.05, 30.0));
  cmd->add_option("--json", o->json_out, "write the figures as JSON ('-': stdout)");
  cmd->add_option("--plots", o->plots_dir, "write formation_ready.png and formation_playing.png here");
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_sim_team_command(*o); });
}

}  // namespace naoloop::cli
