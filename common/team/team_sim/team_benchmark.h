// The in-process benchmark: the assignment methods (claims, posts_roles, auction) at several
// packet-loss rates over several seeds, the figures of `naoloop bench-team` (the DDS bench mirrors
// it with a process per robot). Every run is the robots' own code on bytes through one channel
// model, the GameController's packets lost at the same rate (in_process_run.h).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "team/core/roles.h"
#include "team/team_sim/in_process_run.h"

namespace naoloop::team_sim {

struct TeamBenchmarkConfig {
  std::vector<team::AssignmentMethod> methods{
      team::AssignmentMethod::kClaims, team::AssignmentMethod::kPostsRoles, team::AssignmentMethod::kAuction};
  std::vector<int> loss_percent{0, 10, 30, 50};
  int seeds = 3;              // seeds 1..seeds (the world's and the channel's)
  double duration_s = 300.0;  // per run (default_script)
  bool opponents = true;
  int delay_cycles = 0;
};

// Per method and loss: the mean per run over the seeds of every figure (counts rounded;
// leader_time_to_ball_s: the mean of the runs' medians that exist), and the per-seed figures.
struct TeamBenchmarkResult {
  std::map<team::AssignmentMethod, std::map<int, SyncMetrics>> mean;
  std::map<team::AssignmentMethod, std::map<int, std::vector<SyncMetrics>>> per_seed;
  TeamBenchmarkConfig config;
};

TeamBenchmarkResult run_team_benchmark(const TeamBenchmarkConfig& config);

// Every figure of `runs` as the mean per run (counts rounded; leader_time_to_ball_s the mean of the
// runs' medians that exist; the re-convergence samples pooled).
SyncMetrics mean_over_runs(const std::vector<SyncMetrics>& runs);

// `--quick`: 2 seeds of 150 s (a few seconds of computing).
TeamBenchmarkConfig quick_benchmark_config();

// The team figures of one run, by name: valid_claims_rate, one_leader_rate,
// cycles_two_leaders, cycles_no_leader, longest_two_leader_s, reconverge_p50_s, reconverge_p95_s,
// view_sync_rate, leader_view_sync, cycles_two_keepers, messages_per_min, bytes_per_message,
// budget_exceeded; and two_leader_share (of PLAYING cycles), playing_cycles. NaN where undefined.
std::map<std::string, double> team_figures(const SyncMetrics& metrics);

// {"methods": {"claims" | "posts_roles" | "auction": {"by_loss": {"0": S, ...}}}, "config": {...}}, S the
// team figures (each the mean over the seeds' runs; "ci95": the half-width of the 95 % interval
// of that mean, Student's t over the seeds; "reconverge_pooled_p95_s" over every event of every
// seed) beside the whole-view figures (sync_rate, flicker_per_min, ...).
nlohmann::json benchmark_json(const TeamBenchmarkResult& result);
nlohmann::json metrics_json(const SyncMetrics& metrics);

}  // namespace naoloop::team_sim
