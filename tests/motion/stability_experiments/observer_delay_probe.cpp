// observer_delay_probe [SPEED_MPS] [--seconds S] [--seed N] [--preview FILE] [--push-ns X]: the preview walk
// on the physics NAO (balance controller ours), and two figures of its state observer (preview_walk/
// walk_observer.h), lateral axis (the sway):
//  - the lag of the kinematic CoM behind the CoM the engine commanded, in cycles: the d that makes
//    kinematic(k) closest to commanded(k - d) (RMS, means removed); the observer's delay_cycles;
//  - the RMS distance from the simulator's CoM (this tool's judge only) of the commanded CoM, the raw
//    kinematic CoM and the observer's estimate, each with its mean offset over the walk removed;
//  - with --push-ns X (0.1 s along +x, from behind; negative: from the front; 3 s into the walk): how far
//    the simulator's, the kinematic and the observed CoM get ahead of the commanded one along the push
//    within 1 s of it (the simulator's with its offset before the push removed).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "motion/stability_experiments/experiments.h"

using namespace naoloop::stability_experiments;

namespace {

// RMS of a(k) - b(k - lag) over k >= from, its moving mean over `window` cycles removed (the
// frames' offset and the walk's slow drift over the ground are not the estimate's error).
double centred_rms(const std::vector<double>& a, const std::vector<double>& b, std::size_t from, int lag,
                   std::size_t window = 100) {
  std::vector<double> e;
  for (std::size_t k = from; k < a.size(); ++k) e.push_back(a[k] - b[k - static_cast<std::size_t>(lag)]);
  double sq = 0.0;
  std::size_t n = 0;
  for (std::size_t k = window / 2; k + window / 2 < e.size(); ++k) {
    double mean = 0.0;
    for (std::size_t j = k - window / 2; j < k + window / 2; ++j) mean += e[j];
    mean /= static_cast<double>(window);
    sq += (e[k] - mean) * (e[k] - mean);
    ++n;
  }
  return std::sqrt(sq / static_cast<double>(std::max<std::size_t>(n, 1)));
}

}  // namespace

int main(int argc, char** argv) {
  double speed = 0.2;
  ExperimentPlan plan;
  plan.speed_seconds = 10.0;
  RunSettings settings;
  settings.engine = "preview";
  double push_ns = 0.0;  // along +x (from behind); negative: from the front
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc)
      plan.speed_seconds = std::atof(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      settings.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--push-ns" && i + 1 < argc)
      push_ns = std::atof(argv[++i]);
    else if (a == "--preview" && i + 1 < argc)
      settings.engines.preview = naoloop::preview_walk::load_preview_walk_parameters(argv[++i]);
    else if (a == "--help") {
      std::printf("usage: observer_delay_probe [SPEED_MPS] [--seconds S] [--seed N] [--preview FILE]\n");
      return 0;
    } else
      speed = std::atof(a.c_str());
  }
  std::vector<double> commanded, kinematic, observed, truth;  // lateral, m
  std::size_t walk_from = 0;
  Scenario scenario = forward_walk(plan, speed);
  const double push_at_s = plan.stand_s + 3.0;
  if (push_ns != 0.0) scenario.pushes = {{push_at_s, Eigen::Vector3d(push_ns / 0.1, 0, 0), 0.1}};
  double kinematic_push_m = 0.0, observed_push_m = 0.0, truth_push_m = 0.0;  // along the push, 1 s after it
  double truth_offset_m = 0.0;
  std::uint64_t capture_steps = 0, steps = 0;
  const CycleObserver observer = [&](double time_s, const naoloop::walk::WalkSensors&,
                                     const naoloop::walk::WalkOutput& out,
                                     const naoloop::physics::GroundTruth& t) {
    if (!out.zmp.valid || out.standing_up) return;
    const double sign = push_ns > 0 ? 1.0 : -1.0;
    if (push_ns != 0.0 && time_s < push_at_s) truth_offset_m = t.com_in_world.x() - out.zmp.com_m[0];
    if (push_ns != 0.0 && time_s >= push_at_s && time_s < push_at_s + 1.0) {
      kinematic_push_m = std::max(kinematic_push_m, sign * (out.zmp.kinematic_com_m[0] - out.zmp.com_m[0]));
      observed_push_m = std::max(observed_push_m, sign * (out.zmp.observed_com_m[0] - out.zmp.com_m[0]));
      truth_push_m = std::max(truth_push_m, sign * (t.com_in_world.x() - out.zmp.com_m[0] - truth_offset_m));
    }
    if (walk_from == 0 && out.mode == naoloop::stability::MotionMode::kWalk) walk_from = commanded.size();
    capture_steps = out.zmp.capture_steps;
    steps = out.step_count;
    commanded.push_back(out.zmp.com_m[1]);
    kinematic.push_back(out.zmp.kinematic_com_m[1]);
    observed.push_back(out.zmp.observed_com_m[1]);
    truth.push_back(t.com_in_world.y());
  };
  const RunMetrics m = run_scenario(scenario, named_controller("ours"), settings, nullptr, observer);
  const std::size_t from = std::max<std::size_t>(walk_from, 20);
  std::printf(
      "preview walk at %.2f m/s for %.0f s, seed %llu: %s; %llu steps, %llu moved by the capture step\n",
      speed, plan.speed_seconds, static_cast<unsigned long long>(settings.seed), m.fell ? "FELL" : "stood",
      static_cast<unsigned long long>(steps), static_cast<unsigned long long>(capture_steps));
  int best = 0;
  double best_rms = 1e9;
  for (int lag = 0; lag <= 12; ++lag) {
    // commanded[k] is the CoM for the next cycle: the reading of cycle k + 1 shows it without a lag.
    std::vector<double> shifted(commanded.size(), 0.0);
    for (std::size_t k = 1; k < commanded.size(); ++k) shifted[k] = commanded[k - 1];
    const double rms = centred_rms(kinematic, shifted, from, lag, 1);
    std::printf("  lag %2d cycles: kinematic - commanded RMS %.2f mm\n", lag, 1000 * rms);
    if (rms < best_rms) best_rms = rms, best = lag;
  }
  std::printf("kinematic CoM lag behind the command: %d cycles (%.1f mm RMS)\n", best, 1000 * best_rms);
  if (push_ns != 0.0) {
    std::printf(
        "push %.1f N s: within 1 s the CoM ahead of the commanded one along it, simulator %.1f mm, "
        "kinematic %.1f mm, observed %.1f mm\n",
        push_ns, 1000 * truth_push_m, 1000 * kinematic_push_m, 1000 * observed_push_m);
  }
  std::printf(
      "against the simulator's CoM (lateral, 1 s moving mean of the difference removed), RMS mm: commanded "
      "%.2f, kinematic %.2f, observed %.2f\n",
      1000 * centred_rms(commanded, truth, from, 0), 1000 * centred_rms(kinematic, truth, from, 0),
      1000 * centred_rms(observed, truth, from, 0));
  return 0;
}
