#include "team/team_sim/team_benchmark.h"

#include <cmath>
#include <stdexcept>

namespace naoloop::team_sim {
namespace {

using team::AssignmentMethod;

// Every figure the mean per run (counts rounded); leader_time_to_ball_s the mean of the runs' medians
// that exist.
SyncMetrics mean_of(const std::vector<SyncMetrics>& runs) {
  SyncMetrics m;
  if (runs.empty()) return m;
  const double n = static_cast<double>(runs.size());
  double leader_sum = 0.0;
  int leader_runs = 0;
  double no_leader = 0, two_leaders = 0, two_keepers = 0, aba = 0, episodes = 0, sent = 0, budget = 0,
         counted = 0;
  for (const SyncMetrics& r : runs) {
    m.sync_rate += r.sync_rate / n;
    m.flicker_per_min += r.flicker_per_min / n;
    m.budget_used += r.budget_used / n;
    no_leader += r.cycles_without_leader / n;
    two_leaders += r.cycles_two_leaders / n;
    two_keepers += r.cycles_two_keepers / n;
    aba += r.aba_oscillations / n;
    episodes += r.leader_episodes / n;
    sent += r.messages_sent / n;
    budget += r.message_budget / n;
    counted += r.cycles_counted / n;
    if (std::isfinite(r.leader_time_to_ball_s)) {
      leader_sum += r.leader_time_to_ball_s;
      ++leader_runs;
    }
  }
  const auto round = [](double v) { return static_cast<int>(std::lround(v)); };
  m.cycles_without_leader = round(no_leader);
  m.cycles_two_leaders = round(two_leaders);
  m.cycles_two_keepers = round(two_keepers);
  m.aba_oscillations = round(aba);
  m.leader_episodes = round(episodes);
  m.messages_sent = round(sent);
  m.message_budget = round(budget);
  m.cycles_counted = round(counted);
  m.leader_time_to_ball_s = leader_runs > 0 ? leader_sum / leader_runs : std::nan("");
  return m;
}

}  // namespace

TeamBenchmarkResult run_team_benchmark(const TeamBenchmarkConfig& config) {
  if (config.seeds < 1) throw std::invalid_argument("run_team_benchmark: seeds must be >= 1");
  TeamBenchmarkResult result;
  result.config = config;
  for (AssignmentMethod method : {AssignmentMethod::kPostsRoles, AssignmentMethod::kAuction}) {
    for (int loss : config.loss_percent) {
      std::vector<SyncMetrics> runs;
      for (int seed = 1; seed <= config.seeds; ++seed) {
        InProcessConfig run;
        run.method = method;
        run.world.seed = static_cast<std::uint64_t>(seed);
        run.world.opponents = config.opponents;
        run.world.script = default_script(config.duration_s);
        run.channel.loss_rate = loss / 100.0;
        run.channel.delay_cycles = config.delay_cycles;
        run.channel.message_budget = -1;
        run.channel.seed = static_cast<std::uint64_t>(seed) * 1000003u + static_cast<std::uint64_t>(loss);
        runs.push_back(run_in_process(run).metrics);
      }
      result.mean[method][loss] = mean_of(runs);
      result.per_seed[method][loss] = runs;
    }
  }
  return result;
}

TeamBenchmarkConfig quick_benchmark_config() {
  TeamBenchmarkConfig c;
  c.seeds = 2;
  c.duration_s = 150.0;
  return c;
}

nlohmann::json metrics_json(const SyncMetrics& m) {
  nlohmann::json j;
  j["sync_rate"] = m.sync_rate;
  j["flicker_per_min"] = m.flicker_per_min;
  j["aba_oscillations"] = m.aba_oscillations;
  j["cycles_without_leader"] = m.cycles_without_leader;
  j["cycles_two_leaders"] = m.cycles_two_leaders;
  j["cycles_two_keepers"] = m.cycles_two_keepers;
  j["leader_time_to_ball_s"] = std::isfinite(m.leader_time_to_ball_s)
                                   ? nlohmann::json(m.leader_time_to_ball_s)
                                   : nlohmann::json(nullptr);
  j["leader_episodes"] = m.leader_episodes;
  j["budget_used"] = m.budget_used;
  j["messages_sent"] = m.messages_sent;
  j["message_budget"] = m.message_budget;
  j["cycles_counted"] = m.cycles_counted;
  return j;
}

nlohmann::json benchmark_json(const TeamBenchmarkResult& result) {
  nlohmann::json j;
  for (const auto& [method, by_loss] : result.mean) {
    nlohmann::json& m = j["methods"][team::method_name(method)];
    for (const auto& [loss, metrics] : by_loss) m["by_loss"][std::to_string(loss)] = metrics_json(metrics);
  }
  j["config"] = {{"seeds", result.config.seeds},
                 {"duration_s", result.config.duration_s},
                 {"opponents", result.config.opponents},
                 {"delay_cycles", result.config.delay_cycles},
                 {"loss_percent", result.config.loss_percent},
                 {"transport", "in_process"}};
  return j;
}

}  // namespace naoloop::team_sim
