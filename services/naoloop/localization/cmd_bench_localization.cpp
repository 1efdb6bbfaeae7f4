// naoloop bench-localization: the calibration-aware AMCL against the same filter with B-Human's fixed
// covariance, MRPT's Monte Carlo localization (the baseline) and the project's filter as a plain
// MCL, on the same simulated walks (a game-like path, kidnaps, a mirrored start), each with a
// calibrated robot and with 1 deg of camera pitch left uncalibrated
// (common/localization/localization_bench).
//
//   naoloop bench-localization [--quick] [--seeds N] [--field FILE] [--percept-models FILE] [--json OUT]
//                              [--plots DIR]
// --json writes {"methods": {"amcl"|"fixed_covariance"|"baseline"|"plain_mcl": M}, "config", "targets",
// "notes"},
// M = {"calibrated": T, "pitch_error_1deg": T, "kidnap": {"recovery_median_s", "recovery_p95_s",
// "false_jumps", ...}, "side_correct", "update_ms", ...}, T = {"position_rmse_m", "position_p95_m",
// "heading_rmse_deg", "heading_p95_deg", "nees", "frames"}. --quick: one seed of short walks, the same
// keys. --plots: the field with the true and estimated paths of seed 1. Deterministic for the
// seeds except update_ms (this machine's wall time). A bad field or models file: exit 2.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "calibration/camera/pinhole_camera.h"
#include "command.h"
#include "localization/field/field_dimensions.h"
#include "localization/field/field_model.h"
#include "localization/localization_bench/localization_benchmark.h"
#include "localization/localization_bench/localization_plots.h"
#include "localization/percepts/percept_models_file.h"
#include "localization_commands.h"
#include "platform/kinematics/nao_model.h"
#include "platform/util/input_error.h"

namespace naoloop::cli {
namespace {

struct BenchLocalizationOptions {
  bool quick = false;
  int seeds = 3;
  std::string field_path;
  std::string percept_models_path;
  std::string json_out;
  std::string plots_dir;
};

int run_bench_localization(const BenchLocalizationOptions& o) {
  const field::FieldModel field{field::load_field_dimensions(o.field_path)};
  const kinematics::NaoModel nao = kinematics::NaoModel::load_default();
  const auto cameras = camera::load_default_cameras();
  localization_bench::BenchmarkConfig config;
  config.seeds = o.quick ? 1 : o.seeds;
  if (o.quick) config.durations = localization_bench::quick_durations();
  const percepts::PerceptModels models = percepts::load_percept_models(o.percept_models_path);
  config.settings.aware = models.calibration_aware;
  config.settings.fixed = models.fixed;
  config.settings.orientation_stddev_rad = models.intersection_orientation_stddev_rad;
  if (!o.plots_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.plots_dir, ec);
    if (ec) throw util::InputError("--plots", "", "cannot create " + o.plots_dir + ": " + ec.message());
  }
  const localization_bench::BenchmarkResult result =
      localization_bench::run_localization_benchmark(config, field, nao, cameras);
  localization_bench::print_benchmark(std::cout, result);
  const std::array<double, 2> heights = localization_bench::camera_heights_m(nao, config.settings.camera);
  std::printf(
      "cameras from the NAO's kinematic chain (walk stance): top %.3f m, bottom %.3f m above the ground\n",
      heights[0], heights[1]);
  if (!o.json_out.empty()) {
    std::ofstream file(o.json_out);
    if (!file) throw util::InputError("--json", "", "cannot write " + o.json_out);
    file << localization_bench::benchmark_json(result).dump(2) << "\n";
    if (!file) throw util::InputError("--json", "", "cannot write " + o.json_out);
  }
  if (!o.plots_dir.empty()) {
    for (const std::string& path :
         localization_bench::write_path_plots(result, field.dimensions(), o.plots_dir)) {
      std::cout << "wrote " << path << "\n";
    }
  }
  return kOk;
}

}  // namespace

void add_bench_localization_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchLocalizationOptions>();
  auto* cmd = app.add_subcommand("bench-localization",
                                 "the calibration-aware AMCL against a fixed-covariance filter, MRPT's "
                                 "Monte Carlo localization (baseline) and a plain MCL on simulated walks, "
                                 "kidnaps and a mirrored start, calibrated and with 1 deg of camera pitch "
                                 "uncalibrated");
  cmd->add_flag("--quick", o->quick, "one seed of short walks (the same JSON keys)");
  cmd->add_option("--seeds", o->seeds, "seeds (worlds) per scenario and robot")->check(CLI::Range(1, 100));
  cmd->add_option("--field", o->field_path, "the field file (default: config/field/spl_field.yaml)");
  cmd->add_option("--percept-models", o->percept_models_path,
                  "the percept covariance models (default: config/localization/percept_models.yaml)");
  cmd->add_option("--json", o->json_out, "write the figures as JSON");
  cmd->add_option("--plots", o->plots_dir, "write PNG pictures of the paths here");
  cmd->callback([o, &exit_code] { exit_code = run_bench_localization(*o); });
}

}  // namespace naoloop::cli
