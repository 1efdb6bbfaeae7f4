// naoloop bench-stability: every balance controller (none, unsw, mrl, ours) on every experiment of the
// MRL-SPL report's section 1.2 (common/motion/stability_experiments), with several seeds, in process on the
// physics-simulated NAO (lockstep, 10 ms cycles). Prints one table with ratios against unsw measured in
// the same run, writes the JSON scripts read (--json) and the report's figures as PNG (--plots).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.h"
#include "motion/stability_experiments/stability_benchmark.h"
#include "motion/walk_engines/engine_factory.h"
#include "motion_commands.h"
#include "platform/plot/plot.h"
#include "platform/plot/time_series.h"
#include "platform/util/input_error.h"

namespace naoloop::cli {
namespace {

namespace se = stability_experiments;

struct BenchStabilityOptions {
  bool quick = false;
  int seeds = 0;  // 0: the plan's (3 full, 1 quick)
  std::string json_out;
  std::string plots_dir;
  std::vector<std::string> controllers = {"none", "unsw", "mrl", "ours"};
  std::string balance_path;
  std::string engine = "walk2014";
  unsigned threads = 0;
};

double ratio(double value, double baseline) { return baseline > 0 ? value / baseline : 0.0; }

nlohmann::ordered_json summary_json(const se::ControllerSummary& s) {
  return {
      {"max_impulse_ns",
       {{"front", s.max_impulse_front_ns},
        {"back", s.max_impulse_back_ns},
        {"side_kick", s.max_impulse_side_kick_ns}}},
      {"settle_s", s.settle_s},
      {"peak_torso_rad", s.peak_torso_rad},
      {"rms_torso_rad", s.rms_torso_rad},
      {"falls", s.falls},
      {"runs", s.runs},
      {"max_speed_mps", s.max_speed_mps},
      {"incline_deg_survived", s.incline_deg_survived},
      {"kick",
       {{"peak_torso_rad", s.kick_peak_torso_rad}, {"settle_s", s.kick_settle_s}, {"falls", s.kick_falls}}},
      {"obstacle",
       {{"peak_torso_rad", s.obstacle_peak_torso_rad},
        {"settle_s", s.obstacle_settle_s},
        {"falls", s.obstacle_falls}}},
      {"impulse_falls", s.impulse_falls},
      {"incline_falls", s.incline_falls}};
}

cv::Scalar colour_of(const std::string& name) {
  if (name == "unsw") return {200, 80, 0};  // BGR: blue, as the report's UNSW curve
  if (name == "mrl") return {0, 0, 220};    // red, as the report's MRL curve
  if (name == "ours") return {0, 150, 0};
  return {120, 120, 120};
}

plot::PlotSeries series_of(const std::string& name, const se::Trace& trace, bool reference) {
  plot::PlotSeries s;
  s.name = reference ? "reference" : name;
  s.colour = reference ? cv::Scalar(0, 0, 0) : colour_of(name);
  for (std::size_t k = 0; k < trace.time_s.size(); ++k) {
    s.t_s.push_back(static_cast<double>(k));  // frames (10 ms each)
    s.value.push_back(reference ? trace.reference_rad[k] : trace.angle_rad[k]);
  }
  return s;
}

void write_figures(const std::string& dir, const std::vector<se::ControllerSummary>& results,
                   const se::ExperimentPlan& plan) {
  std::filesystem::create_directories(dir);
  const std::vector<std::string> shown = {"unsw", "mrl", "ours"};
  const auto figure = [&](const std::string& file, const std::string& title, auto trace_of) {
    plot::PlotPanel panel;
    panel.title = title;
    const se::Trace* any = nullptr;
    for (const auto& r : results) {
      if (std::find(shown.begin(), shown.end(), r.controller) == shown.end()) continue;
      const se::Trace* t = trace_of(r);
      if (t == nullptr || t->time_s.empty()) continue;
      panel.series.push_back(series_of(r.controller, *t, false));
      any = t;
    }
    if (any == nullptr) return;
    panel.series.push_back(series_of("", *any, true));
    plot::write_png((std::filesystem::path(dir) / file).string(),
                    plot::draw_time_series({panel}, {}, 1200, 420));
    std::cerr << "bench-stability: wrote " << (std::filesystem::path(dir) / file).string() << "\n";
  };
  std::vector<double> magnitudes = plan.impulse_ns;
  if (magnitudes.size() > 2) magnitudes = {magnitudes.front(), magnitudes[magnitudes.size() / 2]};
  for (double impulse : magnitudes) {
    std::ostringstream file, title;
    file << "walk_in_place_front_" << std::fixed << std::setprecision(1) << impulse << "ns.png";
    title << "torso pitch AngleY (rad) vs frames (10 ms): " << std::setprecision(1) << impulse
          << " N s from the front, walking in place";
    figure(file.str(), title.str(), [impulse](const se::ControllerSummary& r) -> const se::Trace* {
      const auto it = r.front_traces.find(impulse);
      return it == r.front_traces.end() ? nullptr : &it->second;
    });
  }
  std::ostringstream title;
  title << "torso roll AngleX (rad) vs frames (10 ms): " << std::fixed << std::setprecision(1)
        << plan.kick_impulse_ns << " N s from the side during a kick";
  figure("kick_side.png", title.str(),
         [](const se::ControllerSummary& r) -> const se::Trace* { return &r.kick_trace; });
}

void print_table(const std::vector<se::ControllerSummary>& results) {
  const se::ControllerSummary* unsw = nullptr;
  for (const auto& r : results) {
    if (r.controller == "unsw") unsw = &r;
  }
  std::cout << std::left << std::setw(8) << "ctrl" << std::right << std::setw(9) << "front_Ns" << std::setw(9)
            << "back_Ns" << std::setw(9) << "kick_Ns" << std::setw(10) << "settle_s" << std::setw(10)
            << "peak_rad" << std::setw(9) << "rms_rad" << std::setw(11) << "falls/runs" << std::setw(10)
            << "speed_mps" << std::setw(12) << "incline_deg"
            << "\n";
  std::cout << std::fixed;
  for (const auto& r : results) {
    std::ostringstream falls;
    falls << r.falls << "/" << r.runs;
    std::cout << std::left << std::setw(8) << r.controller << std::right << std::setprecision(2)
              << std::setw(9) << r.max_impulse_front_ns << std::setw(9) << r.max_impulse_back_ns
              << std::setw(9) << r.max_impulse_side_kick_ns << std::setw(10) << r.settle_s
              << std::setprecision(3) << std::setw(10) << r.peak_torso_rad << std::setw(9) << r.rms_torso_rad
              << std::setw(11) << falls.str() << std::setw(10) << r.max_speed_mps << std::setprecision(1)
              << std::setw(12) << r.incline_deg_survived << "\n";
  }
  if (unsw == nullptr) return;
  std::cout
      << "ratios against unsw (same run; impulses, speed, incline: higher is better; settle, peak, rms: "
         "lower is better)\n";
  for (const auto& r : results) {
    std::cout << std::left << std::setw(8) << r.controller << std::right << std::setprecision(2)
              << std::setw(9) << ratio(r.max_impulse_front_ns, unsw->max_impulse_front_ns) << std::setw(9)
              << ratio(r.max_impulse_back_ns, unsw->max_impulse_back_ns) << std::setw(9)
              << ratio(r.max_impulse_side_kick_ns, unsw->max_impulse_side_kick_ns) << std::setw(10)
              << ratio(r.settle_s, unsw->settle_s) << std::setw(10)
              << ratio(r.peak_torso_rad, unsw->peak_torso_rad) << std::setw(9)
              << ratio(r.rms_torso_rad, unsw->rms_torso_rad) << std::setw(11) << "" << std::setw(10)
              << ratio(r.max_speed_mps, unsw->max_speed_mps) << std::setw(12)
              << ratio(r.incline_deg_survived, unsw->incline_deg_survived) << "\n";
  }
}

int run_bench_stability(const BenchStabilityOptions& o) {
  se::ExperimentPlan plan = o.quick ? se::ExperimentPlan::quick() : se::ExperimentPlan::full();
  if (o.seeds > 0) {
    plan.seeds.clear();
    for (int k = 1; k <= o.seeds; ++k) plan.seeds.push_back(static_cast<std::uint64_t>(k));
  }
  std::vector<se::ControllerFactory> factories;
  for (const std::string& name : o.controllers)
    factories.push_back(se::named_controller(name, o.balance_path));
  walk_engines::check_engine_name(o.engine);
  se::RunSettings settings;
  settings.engine = o.engine;
  std::cerr << "bench-stability: " << o.engine << " engine, " << o.controllers.size() << " controllers, "
            << plan.seeds.size() << " seed(s), " << (o.quick ? "quick" : "full") << " plan, 10 ms cycles\n";
  std::vector<se::ControllerSummary> results(o.controllers.size());
  std::mutex log_mutex;
  se::parallel_for(
      o.controllers.size(),
      [&](std::size_t i) {
        results[i] = se::run_benchmark(plan, o.controllers[i], factories[i], settings, {},
                                       [&](const std::string& line) {
                                         const std::lock_guard<std::mutex> lock(log_mutex);
                                         std::cerr << "bench-stability: " << line << "\n";
                                       });
      },
      o.threads);
  print_table(results);
  if (!o.json_out.empty()) {
    nlohmann::ordered_json doc;
    doc["quick"] = o.quick;
    doc["seeds"] = plan.seeds;
    doc["cycle_s"] = settings.cycle_s;
    doc["engine"] = o.engine;
    doc["impulse_ns"] = plan.impulse_ns;
    doc["slopes_deg"] = plan.slopes_deg;
    nlohmann::ordered_json controllers = nlohmann::ordered_json::object();
    for (const auto& r : results) controllers[r.controller] = summary_json(r);
    doc["controllers"] = controllers;
    std::ofstream out(o.json_out);
    if (!out) throw util::InputError("--json", "", "cannot write '" + o.json_out + "'");
    out << doc.dump(2) << "\n";
  }
  if (!o.plots_dir.empty()) write_figures(o.plots_dir, results, plan);
  return kOk;
}

}  // namespace

void add_bench_stability_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchStabilityOptions>();
  auto* cmd = app.add_subcommand("bench-stability",
                                 "balance controllers on the report's stability experiments (physics NAO, "
                                 "in process): table with ratios against unsw, JSON, figures");
  cmd->add_flag("--quick", o->quick, "the small configuration CI runs (one seed, short runs)");
  cmd->add_option("--seeds", o->seeds, "seeds 1..N (default 3; quick 1)")->check(CLI::Range(1, 100));
  cmd->add_option("--json", o->json_out, "write the figures as JSON to this file");
  cmd->add_option("--plots", o->plots_dir, "write the report's figures (PNG) into this folder");
  cmd->add_option("--controllers", o->controllers, "controllers to run (default none unsw mrl ours)");
  cmd->add_option("--balance", o->balance_path, "balance gains file (default config/motion/balance.yaml)");
  cmd->add_option("--engine", o->engine, "walking engine: walk2014 (default) or preview");
  cmd->add_option("--threads", o->threads, "worker threads (default: the machine's cores)");
  cmd->callback([o, &exit_code] { exit_code = run_bench_stability(*o); });
}

}  // namespace naoloop::cli
