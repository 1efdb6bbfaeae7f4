// Calibration benchmark: accuracy and solve time of automatic against central numeric derivatives
// on the same samples, the convergence rate from random joint offsets, image against ground-plane
// residuals, and the ground error of the top camera at 1 m and 3 m.
//
//   calibration_benchmark [--trials N] [--noise-px S] [--imu-noise-deg S] [--range-deg R]
//                         [--write-samples FILE]
// Noise: pixels and inertial angles as given (defaults 0.5 px, 0.2 deg: the configured sigmas);
// the template holds the feet exactly and the encoders are exact.
// --write-samples writes one synthetic samples file (hidden offsets in its "truth") and exits.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "calibration/core/calibrator.h"
#include "calibration/core/ground_projection.h"
#include "calibration/core/synthetic.h"

using namespace naoloop::calibration;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Args {
  int trials = 100;
  double noise_px = 0.5;
  double imu_noise_deg = 0.2;
  double range_deg = 6.5;
  std::string write_samples;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "calibration_benchmark: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--trials") {
      a.trials = std::atoi(next().c_str());
    } else if (arg == "--noise-px") {
      a.noise_px = std::atof(next().c_str());
    } else if (arg == "--imu-noise-deg") {
      a.imu_noise_deg = std::atof(next().c_str());
    } else if (arg == "--range-deg") {
      a.range_deg = std::atof(next().c_str());
    } else if (arg == "--write-samples") {
      a.write_samples = next();
    } else {
      std::cerr << "calibration_benchmark: unknown argument '" << arg << "'\n";
      std::exit(2);
    }
  }
  return a;
}

double max_error_deg(const CalibrationResult& r, const ParamVector& truth) {
  double worst = 0.0;
  for (int i = 0; i < kNumParams; ++i) {
    if (r.enabled[i]) worst = std::max(worst, std::abs(r.estimate_rad[i] - truth[i]) / kDeg);
  }
  return worst;
}

bool within_sigmas(const CalibrationResult& r, const ParamVector& truth, double k) {
  for (int i = 0; i < kNumParams; ++i) {
    if (r.enabled[i] && !(std::abs(r.estimate_rad[i] - truth[i]) <= k * r.std_rad[i])) return false;
  }
  return true;
}

double g_imu_noise_rad = 0.0;

SampleSet make(const CalibrationSetup& setup, const ParamVector& hidden, double noise, unsigned seed) {
  SyntheticOptions o;
  o.hidden_offsets_rad = hidden;
  o.pixel_noise_px = noise;
  o.inertial_noise_rad = noise > 0 ? g_imu_noise_rad : 0.0;
  o.seed = seed;
  return make_synthetic_samples(setup, CalibrationSettings::defaults().feet, default_calibration_poses(), o);
}

struct Tally {
  std::vector<double> errors_deg, times_s;
  int converged = 0, accepted = 0, within_02 = 0, within_3sigma = 0, starts = 0, runs = 0;
  void add(const CalibrationResult& r, const ParamVector& truth) {
    const double e = max_error_deg(r, truth);
    errors_deg.push_back(e);
    times_s.push_back(r.solve_time_s);
    converged += r.converged;
    accepted += r.verdict.accepted;
    within_02 += e <= 0.2;
    within_3sigma += within_sigmas(r, truth, 3.0);
    starts += r.starts_tried;
    ++runs;
  }
  static double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? std::nan("") : s / v.size();
  }
};

void print_row(const std::string& name, const Tally& t) {
  std::cout << std::left << std::setw(30) << name << std::right << std::fixed << std::setprecision(3)
            << " median max|err| " << std::setw(9) << std::scientific << std::setprecision(2)
            << Tally::median(t.errors_deg) << " deg, worst "
            << *std::max_element(t.errors_deg.begin(), t.errors_deg.end()) << " deg" << std::fixed
            << std::setprecision(3) << ", time mean " << Tally::mean(t.times_s) << " s, median "
            << Tally::median(t.times_s) << " s, converged " << t.converged << "/" << t.runs << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  g_imu_noise_rad = args.imu_noise_deg * kDeg;
  const CalibrationSetup setup = CalibrationSetup::load_default();
  const CalibrationSettings defaults = CalibrationSettings::defaults();

  if (!args.write_samples.empty()) {
    const ParamVector hidden = random_offsets(defaults.enabled, args.range_deg * kDeg, 1);
    write_samples_file(make(setup, hidden, args.noise_px, 1), args.write_samples);
    std::cout << "wrote " << args.write_samples << " (offsets +-" << args.range_deg << " deg, noise "
              << args.noise_px << " px)\n";
    return 0;
  }

  std::cout << "poses: " << default_calibration_poses().size()
            << " (default set), parameters: 21, offsets uniform +-" << args.range_deg << " deg\n\n";

  // 1. Automatic against numeric derivatives on the same samples.
  const int same = std::min(args.trials, 20);
  for (double noise : {0.0, args.noise_px}) {
    Tally automatic, numeric;
    for (int t = 0; t < same; ++t) {
      const ParamVector hidden = random_offsets(defaults.enabled, args.range_deg * kDeg, 500 + t);
      const SampleSet samples = make(setup, hidden, noise, 900 + t);
      CalibrationSettings s = defaults;
      automatic.add(calibrate(setup, samples, s), hidden);
      s.diff = DiffMode::kNumericCentral;
      numeric.add(calibrate(setup, samples, s), hidden);
    }
    std::cout << "same samples, noise " << noise << " px, " << same << " sets:\n";
    print_row("  automatic (ceres::Jet)", automatic);
    print_row("  numeric (central diff.)", numeric);
    std::cout << "  numeric / automatic time: " << std::setprecision(2)
              << Tally::mean(numeric.times_s) / Tally::mean(automatic.times_s) << "\n\n";
  }

  // 2. Image against ground-plane residual on the same noisy samples.
  {
    Tally image, ground;
    for (int t = 0; t < same; ++t) {
      const ParamVector hidden = random_offsets(defaults.enabled, args.range_deg * kDeg, 700 + t);
      const SampleSet samples = make(setup, hidden, args.noise_px, 1100 + t);
      CalibrationSettings s = defaults;
      image.add(calibrate(setup, samples, s), hidden);
      s.corner_residual = CornerResidual::kGround;
      ground.add(calibrate(setup, samples, s), hidden);
    }
    std::cout << "residual kind, noise " << args.noise_px << " px, " << same << " sets:\n";
    print_row("  image (px)", image);
    print_row("  ground plane (mm)", ground);
    std::cout << "\n";
  }

  // 3. Convergence from random offsets, and the task-oriented ground error.
  Tally all;
  std::vector<double> ground_1m, ground_3m;
  int single_start = 0;
  for (int t = 0; t < args.trials; ++t) {
    const ParamVector hidden = random_offsets(defaults.enabled, args.range_deg * kDeg, 10000 + t);
    const CalibrationResult r = calibrate(setup, make(setup, hidden, args.noise_px, 20000 + t), defaults);
    all.add(r, hidden);
    single_start += r.starts_tried == 1;
    const auto g = ground_projection_errors(setup, defaults.feet, naoloop::kinematics::CameraId::kTop, hidden,
                                            r.estimate_rad, {1.0, 3.0});
    ground_1m.push_back(g[0].error_m * 1e3);
    ground_3m.push_back(g[1].error_m * 1e3);
  }
  std::cout << "convergence, " << args.trials << " trials, offsets +-" << args.range_deg << " deg, noise "
            << args.noise_px << " px (automatic, default strategy):\n"
            << "  converged " << all.converged << ", accepted " << all.accepted << ", first start sufficed "
            << single_start << ", mean starts " << std::setprecision(2) << double(all.starts) / all.runs
            << "\n"
            << "  all parameters within 3 sigma of truth: " << all.within_3sigma
            << ", within 0.2 deg: " << all.within_02 << "\n  max |error| median " << std::setprecision(3)
            << Tally::median(all.errors_deg) << " deg, worst "
            << *std::max_element(all.errors_deg.begin(), all.errors_deg.end()) << " deg\n"
            << "  solve time mean " << Tally::mean(all.times_s) << " s, median " << Tally::median(all.times_s)
            << " s\n"
            << "  top camera ground error at 1 m: median " << std::setprecision(1) << Tally::median(ground_1m)
            << " mm, worst " << *std::max_element(ground_1m.begin(), ground_1m.end())
            << " mm; at 3 m: median " << Tally::median(ground_3m) << " mm, worst "
            << *std::max_element(ground_3m.begin(), ground_3m.end()) << " mm\n";
  return 0;
}
