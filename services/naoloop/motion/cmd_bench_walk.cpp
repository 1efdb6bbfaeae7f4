// naoloop bench-walk: the walking engines side by side (walk2014, preview) on the physics-simulated NAO,
// in process, lockstep and seeded, through the runs of stability_experiments/walk_benchmark.h: the
// fastest forward, backward and sideways speeds held over the ground, the fastest turn, the forward
// walk's heading drift and speed ratio, the ZMP inside the support polygon and its tracking RMS, the
// largest pushes survived walking, the CPU time per cycle. Prints one table (with the ratio preview /
// walk2014), writes the JSON scripts read (--json) and the figures (--plots: CoM, ZMP and feet against
// time; the walk from above).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "command.h"
#include "motion/stability_experiments/walk_benchmark.h"
#include "motion/walk_engines/engine_factory.h"
#include "motion_commands.h"
#include "platform/plot/plot.h"
#include "platform/plot/time_series.h"
#include "platform/util/input_error.h"

namespace naoloop::cli {
namespace {

namespace se = stability_experiments;

struct BenchWalkOptions {
  bool quick = false;
  int seeds = 0;      // 0: the plan's (3 full, 1 quick)
  double hold_s = 0;  // 0: the plan's (60 s full, 30 s quick)
  std::string json_out;
  std::string plots_dir;
  std::vector<std::string> engines = {"walk2014", "preview"};
  std::string controller = "ours";
  std::string balance_path;
  std::string robot_model_dir;  // nao.urdf, nao_masses.yaml and the engines' files of another robot
};

// The robot of --robot-model: DIR/nao.urdf and DIR/nao_masses.yaml for the engines' kinematics and the
// physics, DIR/preview_walk.yaml and DIR/walk.yaml (each if present) for the engines.
void use_robot_model(const std::string& dir, se::RunSettings& settings) {
  namespace fs = std::filesystem;
  for (const char* required : {"nao.urdf", "nao_masses.yaml"}) {
    if (!fs::is_regular_file(fs::path(dir) / required))
      throw util::InputError("--robot-model", "", "'" + dir + "' holds no " + required);
  }
  settings.urdf_path = (fs::path(dir) / "nao.urdf").string();
  settings.masses_path = (fs::path(dir) / "nao_masses.yaml").string();
  const fs::path preview = fs::path(dir) / "preview_walk.yaml", walk2014 = fs::path(dir) / "walk.yaml";
  if (fs::is_regular_file(preview))
    settings.engines.preview = preview_walk::load_preview_walk_parameters(preview.string());
  if (fs::is_regular_file(walk2014))
    settings.engines.walk2014 = walk::load_walk_parameters(walk2014.string());
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json figures_json(const se::EngineFigures& f) {
  return {
      {"forward_mps", f.forward_mps},
      {"forward_commanded_mps", f.forward_commanded_mps},
      {"backward_mps", f.backward_mps},
      {"sideways_mps", f.sideways_mps},
      {"turn_rad_s", f.turn_rad_s},
      {"heading_drift_rad", f.heading_drift_rad},
      {"speed_ratio", f.speed_ratio},
      {"zmp_in_support", number_or_null(f.zmp_in_support)},
      {"zmp_rms_mm", number_or_null(f.zmp_rms_mm)},
      {"max_impulse_ns",
       {{"front", f.max_impulse_front_ns}, {"back", f.max_impulse_back_ns}, {"side", f.max_impulse_side_ns}}},
      {"cycle_us", f.cycle_us},
      {"falls", f.falls},
      {"runs", f.runs}};
}

void print_table(const std::vector<se::EngineFigures>& results) {
  std::cout << std::left << std::setw(10) << "engine" << std::right << std::setw(8) << "fwd" << std::setw(8)
            << "(cmd)" << std::setw(8) << "back" << std::setw(8) << "side" << std::setw(8) << "turn"
            << std::setw(8) << "drift" << std::setw(8) << "ratio" << std::setw(8) << "zmp_in" << std::setw(8)
            << "zmp_mm" << std::setw(8) << "pushF" << std::setw(8) << "pushB" << std::setw(8) << "pushS"
            << std::setw(9) << "cycle_us" << std::setw(11) << "falls/runs\n";
  std::cout << "          (m/s, m/s, m/s, m/s, rad/s, rad, -, fraction, mm, N s, N s, N s, us)\n"
            << std::fixed;
  for (const auto& f : results) {
    std::ostringstream falls;
    falls << f.falls << "/" << f.runs;
    std::cout << std::left << std::setw(10) << f.engine << std::right << std::setprecision(3) << std::setw(8)
              << f.forward_mps << std::setw(8) << f.forward_commanded_mps << std::setw(8) << f.backward_mps
              << std::setw(8) << f.sideways_mps << std::setw(8) << f.turn_rad_s << std::setw(8)
              << f.heading_drift_rad << std::setw(8) << f.speed_ratio << std::setw(8) << f.zmp_in_support
              << std::setprecision(1) << std::setw(8) << f.zmp_rms_mm << std::setprecision(2) << std::setw(8)
              << f.max_impulse_front_ns << std::setw(8) << f.max_impulse_back_ns << std::setw(8)
              << f.max_impulse_side_ns << std::setprecision(1) << std::setw(9) << f.cycle_us << std::setw(11)
              << falls.str() << "\n";
  }
}

plot::PlotSeries series(const std::string& name, cv::Scalar colour, const std::vector<double>& t,
                        const std::vector<double>& v) {
  return {name, colour, t, v};
}

void write_figures(const std::string& dir, const se::EngineFigures& f) {
  const se::WalkTrace& w = f.trace;
  if (w.time_s.empty()) return;
  std::filesystem::create_directories(dir);
  const auto axis = [&](const std::string& title, const std::vector<double>& com,
                        const std::vector<double>& ref, const std::vector<double>& zmp,
                        const std::vector<double>& left, const std::vector<double>& right) {
    plot::PlotPanel p;
    p.title = title;
    p.series = {series("CoM", {0, 150, 0}, w.time_s, com), series("ZMP planned", {0, 0, 0}, w.time_s, ref),
                series("ZMP measured", {0, 0, 220}, w.time_s, zmp),
                series("left sole", {200, 80, 0}, w.time_s, left),
                series("right sole", {0, 140, 220}, w.time_s, right)};
    return p;
  };
  const std::string base = (std::filesystem::path(dir) / f.engine).string();
  plot::write_png(base + "_com_zmp_feet.png",
                  plot::draw_time_series({axis("x forward (m), odometry frame", w.com_x_m, w.zmp_ref_x_m,
                                               w.zmp_x_m, w.left_x_m, w.right_x_m),
                                          axis("y left (m), odometry frame", w.com_y_m, w.zmp_ref_y_m,
                                               w.zmp_y_m, w.left_y_m, w.right_y_m)},
                                         {}, 1400, 360));
  plot::PlotPanel top;
  top.title = "the walk from above: y (m) against x (m)";
  top.x_label = "x forward (m)";
  top.series = {series("CoM (engine)", {0, 150, 0}, w.com_x_m, w.com_y_m),
                series("left sole", {200, 80, 0}, w.left_x_m, w.left_y_m),
                series("right sole", {0, 140, 220}, w.right_x_m, w.right_y_m),
                series("torso (ground truth)", {120, 120, 120}, w.true_x_m, w.true_y_m)};
  plot::write_png(base + "_from_above.png", plot::draw_time_series({top}, {}, 1400, 420));
  std::cerr << "bench-walk: wrote " << base << "_com_zmp_feet.png, " << base << "_from_above.png\n";
}

int run_bench_walk(const BenchWalkOptions& o) {
  for (const std::string& e : o.engines) walk_engines::check_engine_name(e, "--engines");
  se::WalkBenchPlan plan = o.quick ? se::WalkBenchPlan::quick() : se::WalkBenchPlan::full();
  if (o.seeds > 0) {
    plan.seeds.clear();
    for (int k = 1; k <= o.seeds; ++k) plan.seeds.push_back(static_cast<std::uint64_t>(k));
  }
  if (o.hold_s > 0) plan.hold_s = o.hold_s;
  const se::ControllerFactory controller = se::named_controller(o.controller, o.balance_path);
  se::RunSettings settings;
  if (!o.robot_model_dir.empty()) use_robot_model(o.robot_model_dir, settings);
  std::cerr << "bench-walk: " << o.engines.size() << " engine(s) with " << o.controller << ", "
            << plan.seeds.size() << " seed(s), " << plan.hold_s << " s holds, 10 ms cycles\n";
  std::vector<se::EngineFigures> results;
  std::mutex log_mutex;
  for (const std::string& e : o.engines) {
    results.push_back(se::run_walk_benchmark(plan, e, controller, settings, [&](const std::string& line) {
      const std::lock_guard<std::mutex> lock(log_mutex);
      std::cerr << "bench-walk: " << line << "\n";
    }));
  }
  print_table(results);
  if (!o.json_out.empty()) {
    nlohmann::ordered_json doc;
    doc["quick"] = o.quick;
    doc["seeds"] = plan.seeds;
    doc["hold_s"] = plan.hold_s;
    doc["cycle_s"] = settings.cycle_s;
    doc["controller"] = o.controller;
    doc["robot_model"] = o.robot_model_dir.empty() ? "config/robots" : o.robot_model_dir;
    nlohmann::ordered_json engines = nlohmann::ordered_json::object();
    for (const auto& f : results) engines[f.engine] = figures_json(f);
    doc["engines"] = engines;
    std::ofstream out(o.json_out);
    if (!out) throw util::InputError("--json", "", "cannot write '" + o.json_out + "'");
    out << doc.dump(2) << "\n";
  }
  if (!o.plots_dir.empty()) {
    for (const auto& f : results) write_figures(o.plots_dir, f);
  }
  return kOk;
}

}  // namespace

void add_bench_walk_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchWalkOptions>();
  auto* cmd = app.add_subcommand("bench-walk",
                                 "the walking engines side by side on the physics NAO (in process, seeded): "
                                 "speeds held, turn, drift, ZMP, pushes, CPU time; table, JSON, figures");
  cmd->add_flag("--quick", o->quick,
                "the small configuration CI runs (one seed, 30 s holds, coarse ladders)");
  cmd->add_option("--seeds", o->seeds, "seeds 1..N (default 3; quick 1)")->check(CLI::Range(1, 100));
  cmd->add_option("--hold-s", o->hold_s, "hold each speed this long instead (s; smoke tests)")
      ->check(CLI::Range(1.0, 600.0));
  cmd->add_option("--json", o->json_out, "write the figures as JSON to this file");
  cmd->add_option("--plots", o->plots_dir, "write the figures (PNG) into this folder");
  cmd->add_option("--engines", o->engines, "engines to run (default walk2014 preview)");
  cmd->add_option("--controller", o->controller, "balance controller of both engines (default ours)");
  cmd->add_option("--balance", o->balance_path, "balance gains file (default config/motion/balance.yaml)");
  cmd->add_option(
      "--robot-model", o->robot_model_dir,
      "another robot: a folder with nao.urdf, nao_masses.yaml and its preview_walk.yaml / walk.yaml "
      "(e.g. config/robots/long_legs)");
  cmd->callback([o, &exit_code] { exit_code = run_bench_walk(*o); });
}

}  // namespace naoloop::cli
