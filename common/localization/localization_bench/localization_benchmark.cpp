#include "localization/localization_bench/localization_benchmark.h"

#include <chrono>
#include <cstdio>

namespace naoloop::localization_bench {
namespace {

constexpr Calibration kConditions[] = {Calibration::kCalibrated, Calibration::kPitchError1Deg};

// The targets the figures are held against.
constexpr double kTargetRmseM = 0.05, kTargetP95M = 0.12, kTargetHeadingRmseDeg = 2.0,
                 kTargetHeadingP95Deg = 5.0;
constexpr double kTargetRecoveryMedianS = 5.0, kTargetSide = 0.995, kTargetNees = 3.0, kTargetNeesBand = 0.5;
constexpr double kTargetUpdateMs = 1.0, kTargetAwareGrowth = 1.3, kTargetFixedGrowth = 2.0;

// What the baseline is and what of the percepts it takes (mrpt_mcl/README.md says why).
constexpr const char* kNotes =
    "baseline is MRPT 2.5's Monte Carlo localization (libmrpt-slam-dev: CMonteCarloLocalization2D with "
    "CParticleFilter, pfStandardProposal, KLD-sampling within 100..2000 particles, the Gaussian odometry "
    "model of CActionRobotMovement2D) on the same odometry, percepts and resets; its map is a "
    "CSimplePointsMap of the field's paint (every line and the centre circle every 2 cm, the penalty and "
    "centre marks) and each frame's percepts are one CObservationPointCloud scored by the points map's "
    "likelihood field. MRPT takes every percept's position but not an intersection's orientation, a "
    "percept's type or its covariance: a points map has none of them, no metric map of MRPT 2.5 "
    "computes a likelihood for bearing-range observations, and its landmark and beacon maps score "
    "beacon ranges only by a known beacon identity, which the field's repeated features do not give. "
    "MRPT's MCL injects no random particles. plain_mcl is this project's filter as a plain MCL (500 "
    "particles, resampled every update, no KLD, no augmentation, fixed covariance)";

nlohmann::json tracking_json(const TrackingFigures& t) {
  return {{"position_rmse_m", t.position_rmse_m},
          {"position_p95_m", t.position_p95_m},
          {"heading_rmse_deg", t.heading_rmse_deg},
          {"heading_p95_deg", t.heading_p95_deg},
          {"nees", t.nees},
          {"frames", t.frames}};
}

double growth(const MethodFigures& m) {
  const double calibrated = m.tracking.at(Calibration::kCalibrated).position_rmse_m;
  return calibrated > 0.0 ? m.tracking.at(Calibration::kPitchError1Deg).position_rmse_m / calibrated : 0.0;
}

}  // namespace

BenchmarkResult run_localization_benchmark(const BenchmarkConfig& config, const field::FieldModel& field,
                                           const kinematics::NaoModel& nao,
                                           const std::map<std::string, camera::CameraIntrinsics>& cameras) {
  const auto start = std::chrono::steady_clock::now();
  BenchmarkResult result;
  result.config = config;
  const std::vector<MethodSpec> methods = benchmark_methods();
  // runs[method][condition][scenario]: every seed's run.
  std::map<std::string, std::map<Calibration, std::map<std::string, std::vector<RunFrames>>>> runs;
  for (int seed = 1; seed <= config.seeds; ++seed) {
    const auto s = static_cast<std::uint64_t>(seed);
    for (const Scenario& scenario : benchmark_scenarios(field.dimensions(), config.durations, s)) {
      for (const Calibration c : kConditions) {
        const World world = simulate_world(scenario, c, field, nao, cameras, config.settings, s);
        PicturedRuns pictured{scenario.name, c, {}};
        for (const MethodSpec& m : methods) {
          RunFrames run = run_filter(world, scenario, m, field, config.settings, s);
          if (seed == 1) pictured.by_method[m.name] = run;
          runs[m.name][c][scenario.name].push_back(std::move(run));
        }
        if (seed == 1) result.pictured.push_back(std::move(pictured));
      }
    }
  }
  for (const MethodSpec& m : methods) {
    result.methods.push_back(m.name);
    MethodFigures& f = result.figures[m.name];
    std::vector<const RunFrames*> all, kidnap_runs, mirrored_runs;
    std::vector<double> update_ms;
    f.min_particles_seen = 1 << 30;
    for (const Calibration c : kConditions) {
      std::vector<const RunFrames*> tracking;
      for (const auto& [scenario, seeds] : runs[m.name][c]) {
        std::vector<const RunFrames*> these;
        for (const RunFrames& run : seeds) these.push_back(&run);
        f.side_correct_by_run[scenario + " " + calibration_name(c)] =
            side_correct_share(these, config.skip_s);
        for (const RunFrames& run : seeds) {
          all.push_back(&run);
          if (scenario != "kidnap") {
            tracking.push_back(&run);
            f.false_jumps_without_kidnap += false_jumps(run);
          }
          if (scenario == "kidnap" && c == Calibration::kCalibrated) kidnap_runs.push_back(&run);
          if (scenario == "mirrored_start") mirrored_runs.push_back(&run);
          for (const FrameRecord& r : run) {
            update_ms.push_back(r.update_ms);
            f.min_particles_seen = std::min(f.min_particles_seen, r.particles);
            f.max_particles_seen = std::max(f.max_particles_seen, r.particles);
          }
        }
      }
      f.tracking[c] = tracking_figures(tracking, config.skip_s);
    }
    f.kidnap = kidnap_figures(kidnap_runs, all);
    f.side_correct = side_correct_share(all, config.skip_s);
    f.side_correct_mirrored_start = side_correct_share(mirrored_runs, 0.0);
    double sum = 0.0;
    for (const double ms : update_ms) sum += ms;
    f.update_ms = update_ms.empty() ? 0.0 : sum / static_cast<double>(update_ms.size());
    f.update_p95_ms = nearest_rank(update_ms, 0.95);
  }
  result.run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

nlohmann::json benchmark_json(const BenchmarkResult& r) {
  nlohmann::json methods = nlohmann::json::object();
  for (const std::string& name : r.methods) {
    const MethodFigures& f = r.figures.at(name);
    nlohmann::json m;
    for (const Calibration c : kConditions) m[calibration_name(c)] = tracking_json(f.tracking.at(c));
    m["kidnap"] = {{"recovery_median_s", f.kidnap.recovery_median_s},
                   {"recovery_p95_s", f.kidnap.recovery_p95_s},
                   {"false_jumps", f.kidnap.false_jumps},
                   {"false_jumps_without_kidnap", f.false_jumps_without_kidnap},
                   {"kidnaps", f.kidnap.kidnaps},
                   {"recovered", f.kidnap.recovered}};
    m["side_correct"] = f.side_correct;
    m["side_correct_mirrored_start"] = f.side_correct_mirrored_start;
    m["side_correct_by_run"] = f.side_correct_by_run;
    m["update_ms"] = f.update_ms;
    m["update_p95_ms"] = f.update_p95_ms;
    m["particles_min"] = f.min_particles_seen;
    m["particles_max"] = f.max_particles_seen;
    m["rmse_growth_with_pitch_error"] = growth(f);
    methods[name] = m;
  }
  return {{"methods", methods},
          {"config",
           {{"seeds", r.config.seeds},
            {"walk_s", r.config.durations.walk_s},
            {"kidnap_s", r.config.durations.kidnap_s},
            {"kidnaps_per_run", r.config.durations.kidnaps},
            {"mirrored_s", r.config.durations.mirrored_s},
            {"skip_s", r.config.skip_s},
            {"frame_s", 0.1}}},
          {"targets",
           {{"position_rmse_m", kTargetRmseM},
            {"position_p95_m", kTargetP95M},
            {"heading_rmse_deg", kTargetHeadingRmseDeg},
            {"heading_p95_deg", kTargetHeadingP95Deg},
            {"recovery_median_s", kTargetRecoveryMedianS},
            {"side_correct", kTargetSide},
            {"nees", kTargetNees},
            {"update_ms", kTargetUpdateMs},
            {"aware_growth_max", kTargetAwareGrowth},
            {"fixed_growth_min", kTargetFixedGrowth}}},
          {"notes", kNotes},
          {"run_time_s", r.run_time_s}};
}

void print_benchmark(std::ostream& out, const BenchmarkResult& r) {
  char line[256];
  out << "localization benchmark: " << r.config.seeds << " seed(s); walk " << r.config.durations.walk_s
      << " s, kidnap " << r.config.durations.kidnap_s << " s (" << r.config.durations.kidnaps
      << " kidnap(s)), mirrored start " << r.config.durations.mirrored_s << " s; frames of 0.1 s\n";
  out << "baseline: MRPT 2.5's Monte Carlo localization (CMonteCarloLocalization2D, KLD-sampling, a points "
         "map of the field's paint; percept positions only); plain_mcl: this project's filter as a plain "
         "MCL\n\n";
  std::snprintf(line, sizeof(line), "%-17s %-17s %9s %9s %9s %9s %7s\n", "method", "robot", "rmse_m", "p95_m",
                "rmse_deg", "p95_deg", "nees");
  out << line;
  for (const std::string& name : r.methods) {
    for (const Calibration c : kConditions) {
      const TrackingFigures& t = r.figures.at(name).tracking.at(c);
      std::snprintf(line, sizeof(line), "%-17s %-17s %9.3f %9.3f %9.2f %9.2f %7.2f\n", name.c_str(),
                    calibration_name(c), t.position_rmse_m, t.position_p95_m, t.heading_rmse_deg,
                    t.heading_p95_deg, t.nees);
      out << line;
    }
  }
  std::snprintf(line, sizeof(line), "%-17s %-17s %9.3f %9.3f %9.2f %9.2f %7.2f\n", "target", "", kTargetRmseM,
                kTargetP95M, kTargetHeadingRmseDeg, kTargetHeadingP95Deg, kTargetNees);
  out << line << "\n";
  std::snprintf(line, sizeof(line), "%-17s %8s %8s %9s %9s %7s %8s %8s %9s %11s\n", "method", "rec_p50",
                "rec_p95", "recovered", "jumps", "side", "side_mir", "growth", "update_ms", "particles");
  out << line;
  for (const std::string& name : r.methods) {
    const MethodFigures& f = r.figures.at(name);
    char particles[32];
    std::snprintf(particles, sizeof(particles), "%d..%d", f.min_particles_seen, f.max_particles_seen);
    char jumps[32];
    std::snprintf(jumps, sizeof(jumps), "%d (%d)", f.kidnap.false_jumps, f.false_jumps_without_kidnap);
    std::snprintf(line, sizeof(line), "%-17s %8.1f %8.1f %5d/%-3d %9s %7.4f %8.4f %8.2f %9.3f %11s\n",
                  name.c_str(), f.kidnap.recovery_median_s, f.kidnap.recovery_p95_s, f.kidnap.recovered,
                  f.kidnap.kidnaps, jumps, f.side_correct, f.side_correct_mirrored_start, growth(f),
                  f.update_ms, particles);
    out << line;
  }
  std::snprintf(line, sizeof(line), "%-17s %8.1f %8s %9s %9s %7.3f %8.3f %8s %9.3f\n", "target",
                kTargetRecoveryMedianS, "", "", "", kTargetSide, kTargetSide, "", kTargetUpdateMs);
  out << line;
  out << "recovered: kidnaps of the calibrated robot found again (within 0.3 m and 10 deg for 1 s)\n";
  out << "jumps: false jumps in every run (in brackets: in the runs without a kidnap)\n";
  out << "side: share of frames on the right half, every run; side_mir: the mirrored-start runs alone\n";
  out << "growth: position RMSE with 1 deg pitch uncalibrated / calibrated (target: amcl <= "
      << kTargetAwareGrowth << ", fixed_covariance >= " << kTargetFixedGrowth << ")\n\n";

  // Plainly: which targets the calibration-aware filter does not reach.
  const MethodFigures& a = r.figures.at("amcl");
  const TrackingFigures& t = a.tracking.at(Calibration::kCalibrated);
  std::vector<std::string> missed;
  const auto check = [&](bool ok, const std::string& what) {
    if (!ok) missed.push_back(what);
  };
  check(t.position_rmse_m <= kTargetRmseM, "position RMSE");
  check(t.position_p95_m <= kTargetP95M, "position p95");
  check(t.heading_rmse_deg <= kTargetHeadingRmseDeg, "heading RMSE");
  check(t.heading_p95_deg <= kTargetHeadingP95Deg, "heading p95");
  check(std::abs(t.nees - kTargetNees) <= kTargetNeesBand, "NEES 3 +- 0.5");
  check(a.kidnap.recovered == a.kidnap.kidnaps && a.kidnap.recovery_median_s <= kTargetRecoveryMedianS,
        "kidnap recovery (all back, median <= 5 s)");
  check(a.side_correct >= kTargetSide, "side correct");
  check(growth(a) <= kTargetAwareGrowth, "calibration-aware RMSE growth <= 30 % with 1 deg pitch error");
  check(growth(r.figures.at("fixed_covariance")) >= kTargetFixedGrowth,
        "fixed model's RMSE growth >= 2x with 1 deg pitch error");
  check(a.update_ms <= kTargetUpdateMs, "update time <= 1 ms (this machine)");
  if (missed.empty()) {
    out << "amcl reaches every target\n";
  } else {
    out << "amcl does not reach:";
    for (std::size_t i = 0; i < missed.size(); ++i) out << (i == 0 ? " " : "; ") << missed[i];
    out << "\n";
  }
  std::snprintf(line, sizeof(line), "%.1f s in all\n", r.run_time_s);
  out << line;
}

}  // namespace naoloop::localization_bench
