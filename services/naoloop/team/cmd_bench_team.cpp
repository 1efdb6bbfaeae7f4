// naoloop bench-team: the synchronisation figures of both assignment methods at 0, 10, 30 and 50 %
// team message loss over several seeds, each run five naoloop-team processes over DDS
// (sim_team_run.h).
//
//   naoloop bench-team [--quick] [--seeds N] [--seconds S] [--json OUT] [--plots DIR] [--in-process]
// --json writes {"methods": {"posts_roles"|"auction": {"by_loss": {"0"|"10"|"30"|"50": {sync_rate,
// flicker_per_min, cycles_without_leader, cycles_two_leaders, cycles_two_keepers,
// leader_time_to_ball_s (median), budget_used, ...}}}}, "config": ..., "runs": [...]}: each figure the
// mean over the seeds. --plots: the formation in ready and playing (first seed, no loss) and the
// sync rate against loss. --quick: one seed of 100 s per method and loss (about a minute in all).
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
#include "team/team_sim/team_benchmark.h"
#include "team/team_sim/team_plots.h"
#include "team_commands.h"

namespace naoloop::cli {
namespace {

struct BenchTeamOptions {
  bool quick = false;
  bool in_process = false;  // also team_sim's in-process benchmark, for comparison
  int seeds = 3;
  double seconds = 150.0;
  std::string json_out;
  std::string plots_dir;
  dds::DdsFlags dds;
};

team_sim::SyncMetrics mean_of(const std::vector<team_sim::SyncMetrics>& runs) {
  team_sim::SyncMetrics m;
  const double n = static_cast<double>(runs.size());
  double leader_sum = 0.0;
  int leader_n = 0;
  for (const auto& r : runs) {
    m.sync_rate += r.sync_rate / n;
    m.flicker_per_min += r.flicker_per_min / n;
    m.budget_used += r.budget_used / n;
    m.aba_oscillations += r.aba_oscillations;
    m.cycles_without_leader += r.cycles_without_leader;
    m.cycles_two_leaders += r.cycles_two_leaders;
    m.cycles_two_keepers += r.cycles_two_keepers;
    m.messages_sent += r.messages_sent;
    m.message_budget += r.message_budget;
    m.cycles_counted += r.cycles_counted;
    m.leader_episodes += r.leader_episodes;
    if (std::isfinite(r.leader_time_to_ball_s)) {
      leader_sum += r.leader_time_to_ball_s;
      ++leader_n;
    }
  }
  // Counts: the mean per run, rounded.
  const auto per_run = [&](int total) { return static_cast<int>(std::lround(total / n)); };
  m.aba_oscillations = per_run(m.aba_oscillations);
  m.cycles_without_leader = per_run(m.cycles_without_leader);
  m.cycles_two_leaders = per_run(m.cycles_two_leaders);
  m.cycles_two_keepers = per_run(m.cycles_two_keepers);
  m.messages_sent = per_run(m.messages_sent);
  m.message_budget = per_run(m.message_budget);
  m.cycles_counted = per_run(m.cycles_counted);
  m.leader_episodes = per_run(m.leader_episodes);
  m.leader_time_to_ball_s = leader_n > 0 ? leader_sum / leader_n : std::nan("");
  return m;
}

void print_table(const team_sim::TeamBenchmarkResult& bench) {
  std::cout << std::fixed << std::setprecision(3)
            << "method       loss  sync   flicker/min  no_leader  two_leaders"
            << "  two_keepers  leader_to_ball_s  budget_used\n";
  for (const auto& [method, by_loss] : bench.mean) {
    for (const auto& [loss, m] : by_loss) {
      std::cout << std::left << std::setw(12) << team::method_name(method) << std::right << std::setw(5)
                << loss << std::setw(7) << m.sync_rate << std::setw(13) << m.flicker_per_min << std::setw(11)
                << m.cycles_without_leader << std::setw(13) << m.cycles_two_leaders << std::setw(13)
                << m.cycles_two_keepers << std::setw(18) << m.leader_time_to_ball_s << std::setw(13)
                << m.budget_used << "\n";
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
  for (const auto method : {team::AssignmentMethod::kPostsRoles, team::AssignmentMethod::kAuction}) {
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
        if (r.missed_decisions > 0 || r.hash_mismatches > 0) ++failures;
        bench.per_seed[method][loss].push_back(r.metrics);
        runs.push_back(team_coordination::sim_team_json(run, r));
        std::cerr << std::fixed << std::setprecision(3) << "bench-team " << team::method_name(method)
                  << " loss " << loss << " % seed " << seed << ": sync " << r.metrics.sync_rate << ", budget "
                  << r.metrics.budget_used << ", " << r.run_time_s << " s\n";
        if (method == team::AssignmentMethod::kPostsRoles && loss == 0 && seed == 1) pictured = r;
      }
      bench.mean[method][loss] = mean_of(bench.per_seed[method][loss]);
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
  }
  return failures == 0 ? kOk : kFailed;
}

}  // namespace

void add_bench_team_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchTeamOptions>();
  auto* cmd = app.add_subcommand("bench-team",
                                 "synchronisation of both assignment methods against team message "
                                 "loss, five naoloop-team processes over DDS per run");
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
