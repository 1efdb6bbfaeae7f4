// The in-process benchmark: both assignment methods at several packet-loss rates over several
// seeds, the figures of `naoloop bench-team` (the DDS bench mirrors it with a process per robot).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "team/core/roles.h"
#include "team/team_sim/in_process_run.h"

namespace naoloop::team_sim {

struct TeamBenchmarkConfig {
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

// `--quick`: 2 seeds of 150 s (a few seconds of computing).
TeamBenchmarkConfig quick_benchmark_config();

// {"methods": {"posts_roles": {"by_loss": {"0": {sync_rate, flicker_per_min, cycles_without_leader,
// cycles_two_leaders, cycles_two_keepers, leader_time_to_ball_s, budget_used, ...}}}, "auction": ...},
// "config": {...}} — the interface of issue 14.
nlohmann::json benchmark_json(const TeamBenchmarkResult& result);
nlohmann::json metrics_json(const SyncMetrics& metrics);

}  // namespace naoloop::team_sim
