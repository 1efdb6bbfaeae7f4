// team_sim_bench: the in-process team benchmark (team_benchmark.h) from the command line —
// every method at 0, 10, 30 and 50 % loss over seeds 1..N, a table on stdout and the JSON of
// `naoloop bench-team --json` without DDS.
//
//   team_sim_bench [--quick] [--seeds N] [--seconds S] [--json OUT] [--plots DIR] [--no-opponents]
// --quick: 2 seeds of 150 s. --plots DIR (created if missing): rates_vs_loss.png and
// claims_timeline_<method>_loss30.png. Exit code 0, 1 if a file cannot be written, 2 for a bad
// argument.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

#include "team/team_sim/claims_timeline.h"
#include "team/team_sim/team_benchmark.h"
#include "team/team_sim/team_plots.h"

namespace {

using naoloop::team_sim::TeamBenchmarkConfig;

struct Options {
  TeamBenchmarkConfig bench;
  std::string json_out, plots_dir;
};

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--quick") {
      o->bench = naoloop::team_sim::quick_benchmark_config();
    } else if (a == "--help" || a == "-h") {
      std::cout << "team_sim_bench [--quick] [--seeds N] [--seconds S] [--json OUT] [--plots DIR] "
                   "[--no-opponents]\n"
                   "  every team method at 0, 10, 30 and 50 % loss over seeds 1..N (S >= 100 s of game)\n";
      std::exit(0);
    } else if (a == "--seeds" && has_value) {
      char* end = nullptr;
      const long seeds = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || seeds < 1 || seeds > 1000) {
        std::cerr << "team_sim_bench: --seeds must be a whole number from 1 to 1000, not '" << argv[i]
                  << "'\n";
        return false;
      }
      o->bench.seeds = static_cast<int>(seeds);
    } else if (a == "--seconds" && has_value) {
      char* end = nullptr;
      o->bench.duration_s = std::strtod(argv[++i], &end);
      if (*end != '\0' || !std::isfinite(o->bench.duration_s) || o->bench.duration_s < 100.0 ||
          o->bench.duration_s > 3600.0) {
        std::cerr << "team_sim_bench: --seconds must be a number from 100 to 3600, not '" << argv[i] << "'\n";
        return false;
      }
    } else if (a == "--json" && has_value) {
      o->json_out = argv[++i];
    } else if (a == "--plots" && has_value) {
      o->plots_dir = argv[++i];
    } else if (a == "--no-opponents") {
      o->bench.opponents = false;
    } else {
      std::cerr << "team_sim_bench: unknown or incomplete argument " << a << "\n";
      return false;
    }
  }
  return true;
}

void print_table(const nlohmann::json& j) {
  const char* keys[] = {"valid_claims_rate",  "one_leader_rate",    "two_leader_share",
                        "cycles_two_leaders", "cycles_no_leader",   "longest_two_leader_s",
                        "reconverge_p50_s",   "reconverge_p95_s",   "view_sync_rate",
                        "leader_view_sync",   "cycles_two_keepers", "messages_per_min",
                        "bytes_per_message",  "budget_exceeded"};
  std::cout << std::fixed << std::setprecision(3);
  for (const auto& [method, r] : j.at("methods").items()) {
    for (const auto& [loss, s] : r.at("by_loss").items()) {
      std::cout << method << " loss " << loss << " %:";
      for (const char* k : keys) {
        std::cout << " " << k << "=";
        if (s.at(k).is_null()) {
          std::cout << "n/a";
        } else {
          std::cout << s.at(k).get<double>() << "+-"
                    << (s.at("ci95").at(k).is_null() ? 0.0 : s.at("ci95").at(k).get<double>());
        }
      }
      const auto& pooled = s.at("reconverge_pooled_p95_s");
      std::cout << " reconverge_pooled_p95_s=";
      if (pooled.is_null()) {
        std::cout << "n/a\n";
      } else {
        std::cout << pooled.get<double>() << "\n";
      }
    }
  }
}

// rates_vs_loss.png, and per method the timeline of claims of seed 1 at 30 % loss.
void write_plots(const Options& o, const naoloop::team_sim::TeamBenchmarkResult& result) {
  using namespace naoloop;
  team_sim::write_png(o.plots_dir + "/rates_vs_loss.png", team_sim::draw_sync_vs_loss(result));
  for (const auto method : o.bench.methods) {
    team_sim::InProcessConfig run;
    run.method = method;
    run.world.seed = 1;
    run.world.opponents = o.bench.opponents;
    run.world.script = team_sim::default_script(o.bench.duration_s);
    run.channel.loss_rate = 0.3;
    run.channel.message_budget = -1;
    run.channel.seed = 1000003u + 30u;  // the benchmark's channel seed of seed 1 at 30 %
    const std::string name = team::method_name(method);
    team_sim::write_png(o.plots_dir + "/claims_timeline_" + name + "_loss30.png",
                        team_sim::draw_claims_timeline(team_sim::record_claims_timeline(run),
                                                       "claimed roles, " + name + ", 30 % loss, seed 1"));
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) return 2;
  try {
    const auto result = naoloop::team_sim::run_team_benchmark(o.bench);
    const nlohmann::json j = naoloop::team_sim::benchmark_json(result);
    print_table(j);
    if (!o.json_out.empty()) {
      std::ofstream out(o.json_out);
      out << j.dump(2) << "\n";
      if (!out) throw std::runtime_error("cannot write " + o.json_out);
    }
    if (!o.plots_dir.empty()) {
      std::filesystem::create_directories(o.plots_dir);
      write_plots(o, result);
    }
  } catch (const std::exception& e) {
    std::cerr << "team_sim_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
