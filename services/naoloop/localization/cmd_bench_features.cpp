// naoloop bench-features: the field feature detector (common/localization/field_features) on rendered
// images of the field (common/localization/field_render) from many camera poses, both cameras,
// judged against the renderer's truth (common/localization/feature_bench).
//
//   naoloop bench-features [--quick] [--seeds N] [--views N] [--field FILE] [--percept-models FILE]
//                          [--json OUT]
// --json writes {"conditions": {"nominal"|"hard_image"|"pitch_error_1deg": {"types": {type: {"truths",
// "detected", "detection_rate", "detections", "false_positives", "false_positives_per_frame",
// "error_median_m", "error_p95_m", "nees_mean"}}, "frames", "detect_ms_mean", "detect_ms_p95",
// "render_ms_mean"}}, "config", "run_time_s", "notes"}; types: line, L, T, X, centre_circle,
// penalty_mark, goal_post, ball. --quick: one seed of 6 views without anti-aliasing, the same keys.
// Deterministic for the seeds except the times (this machine's). A bad field or models file: exit 2.
#include <fstream>
#include <iostream>
#include <memory>

#include "calibration/camera/pinhole_camera.h"
#include "command.h"
#include "localization/feature_bench/feature_bench.h"
#include "localization/field/field_dimensions.h"
#include "localization/field/field_model.h"
#include "localization/percepts/percept_models_file.h"
#include "localization_commands.h"
#include "platform/kinematics/nao_model.h"
#include "platform/util/input_error.h"

namespace naoloop::cli {
namespace {

struct BenchFeaturesOptions {
  bool quick = false;
  int seeds = 3;
  int views = 30;
  std::string field_path;
  std::string percept_models_path;
  std::string json_out;
};

int run_bench_features(const BenchFeaturesOptions& o) {
  const field::FieldModel field{field::load_field_dimensions(o.field_path)};
  const kinematics::NaoModel nao = kinematics::NaoModel::load_default();
  const auto cameras = camera::load_default_cameras();
  feature_bench::FeatureBenchConfig config =
      o.quick ? feature_bench::quick_config() : feature_bench::FeatureBenchConfig{};
  if (!o.quick) {
    config.seeds = o.seeds;
    config.views_per_seed = o.views;
  }
  config.models = percepts::load_percept_models(o.percept_models_path);
  const feature_bench::FeatureBenchResult result =
      feature_bench::run_feature_benchmark(config, field, nao, cameras);
  feature_bench::print_feature_bench(std::cout, result);
  if (!o.json_out.empty()) {
    std::ofstream file(o.json_out);
    if (!file) throw util::InputError("--json", "", "cannot write " + o.json_out);
    file << feature_bench::feature_bench_json(result).dump(2) << "\n";
    if (!file) throw util::InputError("--json", "", "cannot write " + o.json_out);
  }
  return kOk;
}

}  // namespace

void add_bench_features_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchFeaturesOptions>();
  auto* cmd =
      app.add_subcommand("bench-features",
                         "the field feature detector on rendered images of the field from many camera "
                         "poses, both cameras: detection rate, false positives and ground error per "
                         "feature type, time per frame");
  cmd->add_flag("--quick", o->quick, "one seed of 6 views without anti-aliasing (the same JSON keys)");
  cmd->add_option("--seeds", o->seeds, "seeds (sets of views)")->check(CLI::Range(1, 100));
  cmd->add_option("--views", o->views, "views (robot poses, both cameras) per seed")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--field", o->field_path, "the field file (default: config/field/spl_field.yaml)");
  cmd->add_option("--percept-models", o->percept_models_path,
                  "the percept covariance models (default: config/localization/percept_models.yaml)");
  cmd->add_option("--json", o->json_out, "write the figures as JSON");
  cmd->callback([o, &exit_code] { exit_code = run_bench_features(*o); });
}

}  // namespace naoloop::cli
