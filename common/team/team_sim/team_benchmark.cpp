#include "team/team_sim/team_benchmark.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace naoloop::team_sim {
namespace {

using team::AssignmentMethod;

// The validity figures' means over the runs (the re-convergence samples pooled).
ValidityFigures mean_validity(const std::vector<SyncMetrics>& runs) {
  ValidityFigures f;
  f.valid_claims_rate = f.one_leader_rate = f.leader_view_sync = 0.0;
  const double n = static_cast<double>(runs.size());
  double playing = 0.0;
  for (const SyncMetrics& r : runs) {
    const ValidityFigures& v = r.validity;
    f.valid_claims_rate += v.valid_claims_rate / n;
    f.one_leader_rate += v.one_leader_rate / n;
    f.leader_view_sync += v.leader_view_sync / n;
    f.longest_two_leader_s += v.longest_two_leader_s / n;
    f.reconverge_p50_s += v.reconverge_p50_s / n;
    f.reconverge_p95_s += v.reconverge_p95_s / n;
    f.reconverge_events += v.reconverge_events;
    playing += v.playing_cycles / n;
    f.reconverge_samples_s.insert(f.reconverge_samples_s.end(), v.reconverge_samples_s.begin(),
                                  v.reconverge_samples_s.end());
  }
  f.playing_cycles = static_cast<int>(std::lround(playing));
  return f;
}

}  // namespace

SyncMetrics mean_over_runs(const std::vector<SyncMetrics>& runs) {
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
    m.messages_per_min += r.messages_per_min / n;
    m.bytes_per_message += r.bytes_per_message / n;
    m.budget_exceeded += r.budget_exceeded;
  }
  m.validity = mean_validity(runs);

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

TeamBenchmarkResult run_team_benchmark(const TeamBenchmarkConfig& config) {
  if (config.seeds < 1) throw std::invalid_argument("run_team_benchmark: seeds must be >= 1");
  TeamBenchmarkResult result;
  result.config = config;
  for (AssignmentMethod method : config.methods) {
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
        run.channel.seed = channel_seed(static_cast<std::uint64_t>(seed), loss);
        runs.push_back(run_in_process(run).metrics);
      }
      result.mean[method][loss] = mean_over_runs(runs);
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

std::map<std::string, double> team_figures(const SyncMetrics& m) {
  const ValidityFigures& v = m.validity;
  return {{"valid_claims_rate", v.valid_claims_rate},
          {"one_leader_rate", v.one_leader_rate},
          {"cycles_two_leaders", m.cycles_two_leaders},
          {"cycles_no_leader", m.cycles_without_leader},
          {"longest_two_leader_s", v.longest_two_leader_s},
          {"reconverge_p50_s", v.reconverge_p50_s},
          {"reconverge_p95_s", v.reconverge_p95_s},
          {"view_sync_rate", m.sync_rate},
          {"leader_view_sync", v.leader_view_sync},
          {"cycles_two_keepers", m.cycles_two_keepers},
          {"messages_per_min", m.messages_per_min},
          {"bytes_per_message", m.bytes_per_message},
          {"budget_exceeded", m.budget_exceeded},
          {"two_leader_share",
           v.playing_cycles > 0 ? static_cast<double>(m.cycles_two_leaders) / v.playing_cycles : 0.0},
          {"playing_cycles", v.playing_cycles}};
}

namespace {

// Student's t, 97.5 % quantile, for 1..30 degrees of freedom (beyond: the normal 1.96).
double t975(int dof) {
  static constexpr std::array<double, 30> kT{12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                             2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                             2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                             2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  return dof >= 1 && dof <= 30 ? kT[static_cast<std::size_t>(dof - 1)] : 1.96;
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// The team figures over the seeds: the mean of the finite values and its 95 % half-width.
void add_team_figures(const std::vector<SyncMetrics>& runs, nlohmann::json* s) {
  std::map<std::string, std::vector<double>> values;
  std::vector<double> pooled;
  for (const SyncMetrics& r : runs) {
    for (const auto& [key, v] : team_figures(r)) {
      if (std::isfinite(v))
        values[key].push_back(v);
      else
        values[key];
    }
    pooled.insert(pooled.end(), r.validity.reconverge_samples_s.begin(),
                  r.validity.reconverge_samples_s.end());
  }
  nlohmann::json ci;
  for (const auto& [key, v] : values) {
    const double n = static_cast<double>(v.size());
    double mean = std::numeric_limits<double>::quiet_NaN(), half = mean;
    if (!v.empty()) {
      mean = 0.0;
      for (double x : v) mean += x / n;
      double ss = 0.0;
      for (double x : v) ss += (x - mean) * (x - mean);
      half = v.size() >= 2 ? t975(static_cast<int>(v.size()) - 1) * std::sqrt(ss / (n - 1.0)) / std::sqrt(n)
                           : 0.0;
    }
    (*s)[key] = number_or_null(mean);
    ci[key] = number_or_null(half);
  }
  (*s)["ci95"] = ci;
  std::sort(pooled.begin(), pooled.end());
  (*s)["reconverge_pooled_p95_s"] =
      pooled.empty()
          ? nlohmann::json(nullptr)
          : nlohmann::json(pooled[std::min(pooled.size() - 1,
                                           static_cast<std::size_t>(std::ceil(0.95 * pooled.size())) - 1)]);
  (*s)["reconverge_events"] = pooled.size();
}

}  // namespace

nlohmann::json benchmark_json(const TeamBenchmarkResult& result) {
  nlohmann::json j;
  for (const auto& [method, by_loss] : result.mean) {
    nlohmann::json& m = j["methods"][team::method_name(method)];
    for (const auto& [loss, metrics] : by_loss) {
      nlohmann::json s = metrics_json(metrics);
      const auto runs = result.per_seed.find(method);
      if (runs != result.per_seed.end() && runs->second.count(loss) != 0)
        add_team_figures(runs->second.at(loss), &s);
      m["by_loss"][std::to_string(loss)] = s;
    }
  }
  std::vector<std::string> methods;
  for (auto method : result.config.methods) methods.push_back(team::method_name(method));
  j["config"] = {{"seeds", result.config.seeds},
                 {"duration_s", result.config.duration_s},
                 {"opponents", result.config.opponents},
                 {"delay_cycles", result.config.delay_cycles},
                 {"loss_percent", result.config.loss_percent},
                 {"methods", methods},
                 {"gc_loss", "the team channel's rate"},
                 {"transport", "in_process"}};
  return j;
}

}  // namespace naoloop::team_sim
