#include "motion/stability_experiments/stability_benchmark.h"

#include <algorithm>
#include <cstdio>

namespace naoloop::stability_experiments {
namespace {

std::string format(const char* fmt, const std::string& name, double value) {
  char text[160];
  std::snprintf(text, sizeof(text), fmt, name.c_str(), value);
  return text;
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

namespace {

// One run into the summary: its count, and its fall in the total and in the part's count.
void count_run(const RunMetrics& m, ControllerSummary& out, int& falls) {
  ++out.runs;
  if (m.fell) {
    ++out.falls;
    ++falls;
  }
}

// The fixed walk-in-place impulses, front and back, every seed: medians of settle, peak and RMS.
void run_impulses(const ExperimentPlan& plan, const ControllerFactory& controller, RunSettings& s,
                  ControllerSummary& out) {
  std::vector<double> settle, peak, rms;
  for (double impulse : plan.impulse_ns) {
    for (ImpulseDirection d : {ImpulseDirection::kFront, ImpulseDirection::kBack}) {
      for (std::size_t k = 0; k < plan.seeds.size(); ++k) {
        s.seed = plan.seeds[k];
        Trace trace;
        const bool keep = k == 0 && d == ImpulseDirection::kFront;
        const RunMetrics m =
            run_scenario(walk_in_place_impulse(plan, d, impulse), controller, s, keep ? &trace : nullptr);
        if (keep) out.front_traces[impulse] = std::move(trace);
        count_run(m, out, out.impulse_falls);
        settle.push_back(m.settle_s);
        peak.push_back(m.peak_torso_rad);
        rms.push_back(m.rms_torso_rad);
      }
    }
  }
  out.settle_s = median(settle);
  out.peak_torso_rad = median(peak);
  out.rms_torso_rad = median(rms);
}

// The kick impulse on every seed: medians of settle and peak.
void run_kicks(const ExperimentPlan& plan, const ControllerFactory& controller, RunSettings& s,
               ControllerSummary& out) {
  std::vector<double> settle, peak;
  for (std::size_t k = 0; k < plan.seeds.size(); ++k) {
    s.seed = plan.seeds[k];
    const RunMetrics m = run_scenario(kick_side_impulse(plan, plan.kick_impulse_ns), controller, s,
                                      k == 0 ? &out.kick_trace : nullptr);
    count_run(m, out, out.kick_falls);
    settle.push_back(m.settle_s);
    peak.push_back(m.peak_torso_rad);
  }
  out.kick_settle_s = median(settle);
  out.kick_peak_torso_rad = median(peak);
}

// The obstacle collision on every seed: medians of settle and peak.
void run_obstacles(const ExperimentPlan& plan, const ControllerFactory& controller, RunSettings& s,
                   ControllerSummary& out) {
  std::vector<double> settle, peak;
  for (std::uint64_t seed : plan.seeds) {
    s.seed = seed;
    const RunMetrics m = run_scenario(obstacle_collision(plan), controller, s);
    count_run(m, out, out.obstacle_falls);
    settle.push_back(m.settle_s);
    peak.push_back(m.peak_torso_rad);
  }
  out.obstacle_settle_s = median(settle);
  out.obstacle_peak_torso_rad = median(peak);
}

// Every slope up and down on every seed: the largest slope walked with every smaller one.
void run_inclines(const ExperimentPlan& plan, const ControllerFactory& controller, RunSettings& s,
                  ControllerSummary& out) {
  bool all_smaller_walked = true;
  for (double slope : plan.slopes_deg) {  // the same rule as incline_survived_deg(), from these runs
    bool walked = true;
    for (double signed_slope : {slope, -slope}) {
      for (std::uint64_t seed : plan.seeds) {
        s.seed = seed;
        const RunMetrics m = run_scenario(incline_walk(plan, signed_slope), controller, s);
        count_run(m, out, out.incline_falls);
        walked = walked && !m.fell;
      }
    }
    all_smaller_walked = all_smaller_walked && walked;
    if (all_smaller_walked) out.incline_deg_survived = slope;
  }
}

}  // namespace

ControllerSummary run_benchmark(const ExperimentPlan& plan, const std::string& name,
                                const ControllerFactory& controller, const RunSettings& settings,
                                const BenchmarkParts& parts,
                                const std::function<void(const std::string&)>& progress) {
  const auto say = [&](const std::string& text) {
    if (progress) progress(text);
  };
  ControllerSummary out;
  out.controller = name;
  RunSettings s = settings;
  if (parts.impulses) {
    run_impulses(plan, controller, s, out);
    say(format("%s: walk-in-place impulses: median settle %.2f s", name, out.settle_s));
  }
  if (parts.kick) {
    run_kicks(plan, controller, s, out);
    say(format("%s: kick impulse: median peak %.3f rad", name, out.kick_peak_torso_rad));
  }
  if (parts.obstacle) {
    run_obstacles(plan, controller, s, out);
    say(format("%s: obstacle: median peak %.3f rad", name, out.obstacle_peak_torso_rad));
  }
  if (parts.incline) {
    run_inclines(plan, controller, s, out);
    say(format("%s: incline: %.1f deg up and down", name, out.incline_deg_survived));
  }
  if (parts.bisection) {
    out.max_impulse_front_ns = max_survived_impulse(plan, ImpulseDirection::kFront, controller, settings);
    out.max_impulse_back_ns = max_survived_impulse(plan, ImpulseDirection::kBack, controller, settings);
    out.max_impulse_side_kick_ns =
        max_survived_impulse(plan, ImpulseDirection::kSideKick, controller, settings);
    say(format("%s: largest impulses survived: front %.2f N s", name, out.max_impulse_front_ns));
  }
  if (parts.speed) {
    out.max_speed_mps = max_forward_speed(plan, controller, settings);
    say(format("%s: fastest forward walk: %.3f m/s", name, out.max_speed_mps));
  }
  return out;
}

}  // namespace naoloop::stability_experiments
