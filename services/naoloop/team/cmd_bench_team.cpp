// naoloop bench-team: what a team cares about, for the three assignment methods (claims,
// posts_roles, auction) at 0, 10, 30 and 50 % loss of team messages and GameController packets over
// several seeds, each run five naoloop-team processes over DDS (sim_team_run.h).
//
//   naoloop bench-team [--quick] [--seeds N] [--seconds S] [--json OUT] [--plots DIR] [--in-process]
// --json writes {"methods": {"claims"|"posts_roles"|"auction": {"by_loss": {"0"|"10"|"30"|"50": S}}},
// "config": ..., "runs": [...]}, S the team figures (valid_claims_rate, one_leader_rate,
// cycles_two_leaders, cycles_no_leader, longest_two_leader_s, reconverge_p50_s, reconverge_p95_s,
// view_sync_rate, leader_view_sync, cycles_two_keepers, messages_per_min, bytes_per_message,
// budget_exceeded: each the mean over the seeds, "ci95" beside them the half-width of its 95 %
// interval) beside the whole-view figures (sync_rate, flicker_per_min, ...). --plots: the formation
// in ready and playing (first method, first seed, no loss), the rates against loss
// (sync_vs_loss.png) and the claims timeline at 30 % loss (claims_timeline.png). --quick: one seed
// of 100 s per method and loss. Exit 1 if a robot missed a decision or the budget was exceeded.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_on_signal.h"
#include "team/team_coordination/sim_team_report.h"
#include "team/team_coordination/sim_team_run.h"
#include "team/team_sim/claims_timeline.h"
#include "team/team_sim/team_benchmark.h"
#include "team/team_sim/team_plots.h"
#include "team_commands.h"

namespace naoloop::cli {
namespace {

constexpr int kTimelineLoss = 30;  // the claims timeline of --plots: seed 1 at this loss

struct BenchTeamOptions {
  bool quick = false;
  bool in_process = false;  // also team_sim's in-process benchmark, for comparison
  int seeds = 3;
  double seconds = 150.0;
  std::string json_out;
  std::string plots_dir;
  dds::DdsFlags dds;
};

// What a team cares about, a row per method and loss (means over the seeds).
void print_table(const team_sim::TeamBenchmarkResult& bench) {
  std::cout << std::fixed << std::setprecision(3)
            << "method       loss  valid_claims  one_leader  two_leaders  reconverge_p95_s  view_sync"
            << "  leader_sync  msgs/min  bytes/msg  over_budget\n";
  for (const auto& [method, by_loss] : bench.mean) {
    for (const auto& [loss, m] : by_loss) {
      std::cout << std::left << std::setw(12) << team::method_name(method) << std::right << std::setw(5)
                << loss << std::setw(14) << m.validity.valid_claims_rate << std::setw(12)
                << m.validity.one_leader_rate << std::setw(13) << m.cycles_two_leaders << std::setw(18)
                << m.validity.reconverge_p95_s << std::setw(11) << m.sync_rate << std::setw(13)
                << m.validity.leader_view_sync << std::setw(10) << m.messages_per_min << std::setw(11)
                << m.bytes_per_message << std::setw(13) << m.budget_exceeded << "\n";
    }
  }
}

int run_bench_team(BenchTeamOptions& o) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  if (o.quick) {
    o.seeds = 1;
    o.seconds = 100.0;
  }
  team_sim::TeamBenchmarkResult bench;
  bench.config.seeds = o.seeds;
  bench.config.duration_s = o.seconds;
  bench.config.opponents = true;
  nlohmann::json runs = nlohmann::json::array();
  const auto start = std::chrono::steady_clock::now();
  std::optional<team_coordination::SimTeamResult> pictured;
  int failures = 0;
  std::optional<team_coordination::SimTeamResult> timeline_run;
  for (const auto method : bench.config.methods) {
    for (const int loss : bench.config.loss_percent) {
      for (int seed = 1; seed <= o.seeds; ++seed) {
        team_coordination::SimTeamOptions run;
        run.method = method;
        run.loss_percent = loss;
        run.seed = static_cast<std::uint64_t>(seed);
        run.seconds = o.seconds;
        run.dds = o.dds.resolve();
        team_coordination::SimTeamResult r;
        try {
          r = team_coordination::run_sim_team(run, stop);
        } catch (const team_coordination::SimTeamInterrupted& e) {
          std::cerr << "naoloop bench-team: " << e.what() << "\n";
          return kInterrupted;
        }
        if (r.missed_decisions > 0 || r.hash_mismatches > 0 || r.over_budget > 0) ++failures;
        bench.per_seed[method][loss].push_back(r.metrics);
        runs.push_back(team_coordination::sim_team_json(run, r));
        std::cerr << std::fixed << std::setprecision(3) << "bench-team " << team::method_name(method)
                  << " loss " << loss << " % seed " << seed << ": valid claims "
                  << r.metrics.validity.valid_claims_rate << ", view sync " << r.metrics.sync_rate
                  << ", budget " << r.metrics.budget_used << ", " << r.run_time_s << " s\n";
        if (method == bench.config.methods.front() && loss == 0 && seed == 1) pictured = r;
        if (method == team::AssignmentMethod::kClaims && loss == kTimelineLoss && seed == 1) timeline_run = r;
      }
      bench.mean[method][loss] = team_sim::mean_over_runs(bench.per_seed[method][loss]);
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  print_table(bench);
  std::optional<team_sim::TeamBenchmarkResult> in_process;
  if (o.in_process) {
    in_process = team_sim::run_team_benchmark(bench.config);
    std::cout << "in one process (team_sim's channel and send policy, the same worlds):\n";
    print_table(*in_process);
  }
  std::cout << "over DDS, " << o.seeds << " seed(s) of " << o.seconds << " s each, " << total_s
            << " s in all\n";

  if (!o.json_out.empty()) {
    nlohmann::json j = team_sim::benchmark_json(bench);
    j["transport"] = "dds";
    j["runs"] = runs;
    j["run_time_s"] = total_s;
    if (in_process) j["in_process"] = team_sim::benchmark_json(*in_process);
    std::ofstream file(o.json_out);
    if (!file) throw util::InputError("--json", "", "cannot write " + o.json_out);
    file << j.dump(2) << "\n";
  }
  if (!o.plots_dir.empty()) {
    if (pictured) team_coordination::write_formation_plots(*pictured, o.plots_dir, "");
    team_sim::write_png(o.plots_dir + "/sync_vs_loss.png", team_sim::draw_sync_vs_loss(bench));
    if (timeline_run)
      team_sim::write_png(
          o.plots_dir + "/claims_timeline.png",
          team_sim::draw_claims_timeline(timeline_run->timeline,
                                         "claims at 30 % loss, seed 1, over DDS: the role each "
                                         "robot claims"));
  }
  return failures == 0 ? kOk : kFailed;
}

}  // namespace

void add_bench_team_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchTeamOptions>();
  auto* cmd = app.add_subcommand("bench-team",
                                 "the team's figures (valid claims, one Leader, re-convergence, view "
                                 "sync) of claims, posts_roles and auction against packet loss, five "
                                 "naoloop-team processes over DDS per run");
  cmd->add_flag("--quick", o->quick, "one seed of 100 s per method and loss");
  cmd->add_flag("--in-process", o->in_process,
                "also run team_sim's in-process benchmark on the same worlds, for comparison");
  cmd->add_option("--seeds", o->seeds, "seeds per method and loss")->check(CLI::Range(1, 100));
  cmd->add_option("--seconds", o->seconds, "simulated seconds per run")->check(CLI::Range(10.0, 3600.0));
  cmd->add_option("--json", o->json_out, "write the figures as JSON");
  cmd->add_option("--plots", o->plots_dir, "write the PNG pictures here");
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_bench_team(*o); });
}

}  // namespace naoloop::cli
