// naoloop tune-balance --controller NAME --method tyreus-luyben|nelder-mead [--out FILE]: tunes a balance
// controller's gains on the simulated stability experiments (common/motion/stability_experiments/tuning.h)
// and writes them as a balance.yaml section whose comment gives the command, the objective and the date-free
// run description (so the shipped gains can be reproduced).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.h"
#include "motion/stability_experiments/tuning.h"
#include "motion_commands.h"
#include "platform/util/input_error.h"

namespace naoloop::cli {
namespace {

namespace se = stability_experiments;

struct TuneBalanceOptions {
  std::string controller;
  std::string method = "nelder-mead";
  std::string out;
  int iterations = 40;
  int seeds = 1;
  bool quick = false;
};

int run_tune_balance(const TuneBalanceOptions& o) {
  se::TuningPlan plan;
  plan.iterations = o.iterations;
  if (o.quick) plan.tuning_impulses_ns = {2.0};  // one impulse each way: a smoke test of the tuner
  plan.experiments.seeds.clear();
  for (int k = 1; k <= o.seeds; ++k) plan.experiments.seeds.push_back(static_cast<std::uint64_t>(k));
  const se::RunSettings settings;
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("naoloop-tune-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  const std::vector<se::GainSpec> gains = se::tunable_gains(o.controller);  // InputError for an unknown one
  std::cerr << "tune-balance: " << o.controller << " by " << o.method << "\n";
  se::TuningResult result;
  if (o.method == "nelder-mead") {
    const std::string path = (scratch / "trial.yaml").string();
    const auto objective = [&](const std::vector<double>& values) {
      std::ofstream(path) << se::gains_yaml(o.controller, gains, values);
      return se::tuning_objective(plan, se::named_controller(o.controller, path), settings);
    };
    result = se::nelder_mead(gains, objective, plan.iterations, [](int iteration, double best) {
      std::cerr << "tune-balance: iteration " << iteration << ": best objective " << best << "\n";
    });
  } else {
    result = se::tyreus_luyben(o.controller, plan, settings, scratch.string(), [](const std::string& line) {
      std::cerr << "tune-balance: " << line << "\n";
    });
  }
  std::filesystem::remove_all(scratch);

  std::ostringstream text;
  text << "# Tuned by: naoloop tune-balance --controller " << o.controller << " --method " << o.method
       << " --iterations " << o.iterations << " --seeds " << o.seeds << (o.quick ? " --quick" : "") << "\n"
       << "# objective " << result.objective << " after " << result.evaluations
       << " evaluations (common/motion/stability_experiments/tuning.h; lower is better)\n";
  if (!result.notes.empty()) text << "# " << result.notes << "\n";
  text << se::gains_yaml(o.controller, result.gains, result.values);
  std::cout << text.str();
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    if (!out) throw util::InputError("--out", "", "cannot write '" + o.out + "'");
    out << text.str();
  }
  return kOk;
}

}  // namespace

void add_tune_balance_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<TuneBalanceOptions>();
  auto* cmd = app.add_subcommand("tune-balance",
                                 "tune a balance controller's gains on the simulated stability experiments");
  cmd->add_option("--controller", o->controller, "unsw, mrl, ours or torso_p")->required();
  cmd->add_option("--method", o->method, "tyreus-luyben or nelder-mead (default)")
      ->check(CLI::IsMember({"tyreus-luyben", "nelder-mead"}));
  cmd->add_option("--out", o->out, "write the gains section (YAML) to this file");
  cmd->add_option("--iterations", o->iterations, "simplex steps (nelder-mead; default 40)")
      ->check(CLI::Range(0, 10000));
  cmd->add_option("--seeds", o->seeds, "seeds 1..N per objective evaluation (default 1)")
      ->check(CLI::Range(1, 20));
  cmd->add_flag("--quick", o->quick, "a smaller objective (one impulse each way): for tests");
  cmd->callback([o, &exit_code] { exit_code = run_tune_balance(*o); });
}

}  // namespace naoloop::cli
