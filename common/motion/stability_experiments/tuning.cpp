#include "motion/stability_experiments/tuning.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "platform/util/input_error.h"

namespace naoloop::stability_experiments {

std::vector<GainSpec> tunable_gains(const std::string& controller) {
  if (controller == "unsw") return {{"divisor", 25.0, 5.0, 100.0}, {"filter_alpha", 0.8, 0.0, 0.95}};
  if (controller == "mrl") {
    return {{"yp", -0.5, -3.0, 0.0},
            {"yi", 0.0, -1.0, 0.0},
            {"yd", -0.04, -0.2, 0.0},
            {"xp", -0.5, -3.0, 0.0},
            {"xd", -0.04, -0.2, 0.0}};
  }
  if (controller == "ours") {
    return {{"ankle_pitch_gain", 0.1, 0.0, 0.6},       {"ankle_pitch_rate_gain", 0.04, 0.0, 0.15},
            {"hip_pitch_gain", 0.3, -0.6, 0.8},        {"step_gain", 0.5, 0.0, 3.0},
            {"step_dead_band_rad", 0.06, 0.0, 0.2},    {"ankle_roll_gain", 0.1, 0.0, 0.6},
            {"ankle_roll_rate_gain", 0.02, 0.0, 0.15}, {"hip_roll_gain", 0.0, -0.6, 0.6}};
  }
  if (controller == "torso_p") {
    return {
        {"pitch_gain", 0.1, 0.0, 1.0}, {"pitch_rate_gain", 0.02, 0.0, 0.2}, {"roll_gain", 0.05, 0.0, 1.0}};
  }
  throw util::InputError("--controller", "",
                         "cannot tune '" + controller + "' (tunable: unsw, mrl, ours, torso_p)");
}

std::string gains_yaml(const std::string& controller, const std::vector<GainSpec>& gains,
                       const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(6);
  out << controller << ":\n";
  for (std::size_t i = 0; i < gains.size(); ++i) out << "  " << gains[i].key << ": " << values[i] << "\n";
  return out.str();
}

namespace {

double run_cost(const RunMetrics& m, double window_s, double fell_in_window_at_s) {
  if (m.fell) return 10.0 + std::max(0.0, window_s - fell_in_window_at_s);
  return m.settle_s + 10.0 * m.rms_torso_rad;
}

}  // namespace

double tuning_objective(const TuningPlan& plan, const ControllerFactory& controller,
                        const RunSettings& settings) {
  const ExperimentPlan& e = plan.experiments;
  std::vector<Scenario> runs;
  for (double impulse : plan.tuning_impulses_ns) {
    runs.push_back(walk_in_place_impulse(e, ImpulseDirection::kFront, impulse));
    runs.push_back(walk_in_place_impulse(e, ImpulseDirection::kBack, impulse));
  }
  runs.push_back(kick_side_impulse(e, e.kick_impulse_ns));
  runs.push_back(forward_walk(e, plan.tuning_speed_mps));
  RunSettings s = settings;
  walk_engines::lift_forward_limit(s.engine, plan.tuning_speed_mps, s.engines);
  double total = 0;
  for (std::uint64_t seed : e.seeds) {
    s.seed = seed;
    for (const Scenario& scenario : runs) {
      const RunMetrics m = run_scenario(scenario, controller, s);
      const double window_s = scenario_seconds(scenario) - scenario.window_start_s;
      total += run_cost(m, window_s, m.fell_at_s - scenario.window_start_s);
    }
  }
  return total;
}

TuningResult nelder_mead(const std::vector<GainSpec>& gains, const Objective& objective, int iterations,
                         const std::function<void(int, double)>& progress) {
  const std::size_t n = gains.size();
  const auto clamp = [&](std::vector<double> x) {
    for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], gains[i].min, gains[i].max);
    return x;
  };
  TuningResult result;
  result.gains = gains;
  const auto eval = [&](const std::vector<double>& x) {
    ++result.evaluations;
    return objective(x);
  };
  std::vector<std::vector<double>> simplex;
  std::vector<double> x0;
  for (const GainSpec& g : gains) x0.push_back(g.initial);
  simplex.push_back(clamp(x0));
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> x = x0;
    const double step = 0.2 * (gains[i].max - gains[i].min);
    x[i] = x[i] + step <= gains[i].max ? x[i] + step : x[i] - step;
    simplex.push_back(clamp(x));
  }
  std::vector<double> f;
  for (const auto& x : simplex) f.push_back(eval(x));
  for (int it = 0; it < iterations; ++it) {
    std::vector<std::size_t> order(n + 1);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
    std::vector<std::vector<double>> s2;
    std::vector<double> f2;
    for (std::size_t k : order) {
      s2.push_back(simplex[k]);
      f2.push_back(f[k]);
    }
    simplex = s2;
    f = f2;
    if (progress) progress(it, f[0]);
    std::vector<double> centroid(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < n; ++i) centroid[i] += simplex[k][i] / static_cast<double>(n);
    }
    const auto along = [&](double t) {
      std::vector<double> x(n);
      for (std::size_t i = 0; i < n; ++i) x[i] = centroid[i] + t * (simplex[n][i] - centroid[i]);
      return clamp(x);
    };
    const std::vector<double> xr = along(-1.0);
    const double fr = eval(xr);
    if (fr < f[0]) {
      const std::vector<double> xe = along(-2.0);
      const double fe = eval(xe);
      simplex[n] = fe < fr ? xe : xr;
      f[n] = std::min(fe, fr);
    } else if (fr < f[n - 1]) {
      simplex[n] = xr;
      f[n] = fr;
    } else {
      const std::vector<double> xc = along(fr < f[n] ? -0.5 : 0.5);
      const double fc = eval(xc);
      if (fc < std::min(fr, f[n])) {
        simplex[n] = xc;
        f[n] = fc;
      } else {  // shrink towards the best
        for (std::size_t k = 1; k <= n; ++k) {
          for (std::size_t i = 0; i < n; ++i)
            simplex[k][i] = simplex[0][i] + 0.5 * (simplex[k][i] - simplex[0][i]);
          simplex[k] = clamp(simplex[k]);
          f[k] = eval(simplex[k]);
        }
      }
    }
  }
  const std::size_t best = static_cast<std::size_t>(std::min_element(f.begin(), f.end()) - f.begin());
  result.values = simplex[best];
  result.objective = f[best];
  return result;
}

namespace {

struct TlKeys {
  std::string p, i, d;            // d or i empty: the controller has none
  double sign = 1.0;              // the sign of a stabilising gain
  std::vector<std::string> zero;  // other feedback switched off during the search
};

TlKeys tl_keys(const std::string& controller) {
  if (controller == "mrl") return {"yp", "yi", "yd", -1.0, {"xp", "xi", "xd"}};
  if (controller == "ours") {
    return {"ankle_pitch_gain",
            "",
            "ankle_pitch_rate_gain",
            1.0,
            {"hip_pitch_gain", "step_gain", "hip_roll_gain", "ankle_roll_gain", "ankle_roll_rate_gain"}};
  }
  if (controller == "torso_p")
    return {"pitch_gain", "", "pitch_rate_gain", 1.0, {"roll_gain", "roll_rate_gain"}};
  throw util::InputError(
      "--controller", "",
      "tyreus-luyben needs a proportional gain; '" + controller + "' has none (use nelder-mead)");
}

std::string write_trial(const std::string& dir, const std::string& controller, const std::string& text) {
  const std::string path = dir + "/tl-" + controller + ".yaml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TuningResult tyreus_luyben(const std::string& controller, const TuningPlan& plan, const RunSettings& settings,
                           const std::string& scratch_dir,
                           const std::function<void(const std::string&)>& progress) {
  const TlKeys keys = tl_keys(controller);
  ExperimentPlan e = plan.experiments;
  e.after_s = std::max(e.after_s, 4.0);
  const Scenario scenario =
      walk_in_place_impulse(e, ImpulseDirection::kFront, plan.tuning_impulses_ns.front());
  TuningResult result;
  double ku = 0, pu = 0;
  for (double k = 0.02; k < 20.0; k *= 1.5) {
    std::ostringstream yaml;
    yaml << controller << ":\n  " << keys.p << ": " << keys.sign * k << "\n";
    if (!keys.i.empty()) yaml << "  " << keys.i << ": 0\n";
    if (!keys.d.empty()) yaml << "  " << keys.d << ": 0\n";
    for (const std::string& z : keys.zero) yaml << "  " << z << ": 0\n";
    if (controller == "mrl") yaml << "  min_theta_y_rad: -1\n  max_theta_y_rad: 1\n";
    const std::string path = write_trial(scratch_dir, controller, yaml.str());
    Trace trace;
    const RunMetrics m = run_scenario(scenario, named_controller(controller, path), settings, &trace);
    ++result.evaluations;
    // The response after the push: first and last second's amplitude, zero crossings of error - mean.
    std::vector<double> err;
    for (std::size_t c = 0; c < trace.time_s.size(); ++c) {
      if (trace.time_s[c] >= scenario.window_start_s)
        err.push_back(trace.angle_rad[c] - trace.reference_rad[c]);
    }
    const std::size_t second = static_cast<std::size_t>(std::lround(1.0 / settings.cycle_s));
    bool sustained = m.fell;
    if (!m.fell && err.size() > 2 * second) {
      const double mean = std::accumulate(err.begin(), err.end(), 0.0) / static_cast<double>(err.size());
      double first = 0, last = 0;
      for (std::size_t c = 0; c < second; ++c) first = std::max(first, std::abs(err[c] - mean));
      for (std::size_t c = err.size() - second; c < err.size(); ++c)
        last = std::max(last, std::abs(err[c] - mean));
      sustained = last >= first;
      std::vector<std::size_t> crossings;
      for (std::size_t c = 1; c < err.size(); ++c) {
        if ((err[c - 1] - mean) * (err[c] - mean) < 0) crossings.push_back(c);
      }
      if (crossings.size() >= 3) {
        pu = 2.0 * static_cast<double>(crossings.back() - crossings.front()) * settings.cycle_s /
             static_cast<double>(crossings.size() - 1);
      }
      if (progress) {
        std::ostringstream line;
        line << "P " << k << ": amplitude first " << first << " rad, last " << last << " rad, period " << pu
             << " s";
        progress(line.str());
      }
    } else if (progress) {
      progress("P " + std::to_string(k) + ": fell");
    }
    if (sustained) {
      ku = k;
      break;
    }
  }
  if (ku == 0) ku = 20.0;
  if (pu <= 0) pu = 1.0;  // no period measured before the ultimate gain: the walk's ~1 Hz rocking
  const double kp = ku / 2.2, ti = 2.2 * pu, td = pu / 6.3;
  result.gains = {{keys.p, 0, -100, 100}};
  result.values = {keys.sign * kp};
  if (!keys.i.empty()) {
    result.gains.push_back({keys.i, 0, -100, 100});
    result.values.push_back(keys.sign * kp / ti);
  }
  if (!keys.d.empty()) {
    result.gains.push_back({keys.d, 0, -100, 100});
    result.values.push_back(keys.sign * kp * td);
  }
  std::ostringstream notes;
  notes << "K_u " << ku << ", P_u " << pu << " s -> K_p " << kp << ", T_i " << ti << " s, T_d " << td << " s";
  result.notes = notes.str();
  const std::string path =
      write_trial(scratch_dir, controller, gains_yaml(controller, result.gains, result.values));
  result.objective = tuning_objective(plan, named_controller(controller, path), settings);
  ++result.evaluations;
  return result;
}

}  // namespace naoloop::stability_experiments
