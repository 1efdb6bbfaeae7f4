// Gain tuning on the simulated experiments (naoloop tune-balance):
//
// objective(gains) = sum over the tuning runs r of  cost(r),
//   cost(r) = fell ? 10 + (window left when it fell, s) : settle_s + 10 rms_torso_rad
// runs (seeds of the plan): walking in place with impulses from the front and the back at each of
// tuning_impulses_ns, the kick impulse at kick_impulse_ns, and a forward walk at tuning_speed_mps for
// speed_seconds. Lower is better; a fall costs more than any run that stays up.
//
// Methods:
//   nelder-mead     the downhill simplex over the controller's tunable gains (tunable_gains()), gains
//                   clamped to their ranges, a start simplex of 20 % of each range, `iterations` steps.
//   tyreus-luyben   the report's attempt: the proportional gain alone (integral and derivative gains 0)
//                   raised by factors of 1.5 until the walk-in-place impulse response no longer decays
//                   (ultimate gain K_u: the error's last-second amplitude >= its first-second amplitude,
//                   or a fall), the ultimate period P_u from the zero crossings of that response, then
//                   K_p = K_u / 2.2, T_i = 2.2 P_u, T_d = P_u / 6.3 (I gain K_p / T_i, D gain K_p T_d).
//                   Only for controllers with a proportional gain (mrl, ours, torso_p).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motion/stability_experiments/experiments.h"

namespace naoloop::stability_experiments {

struct GainSpec {
  std::string key;  // the key in the controller's balance.yaml section
  double initial = 0, min = 0, max = 0;
};

// The gains the tuner varies for a controller; InputError for a controller it cannot tune.
std::vector<GainSpec> tunable_gains(const std::string& controller);

// "controller:\n  key: value\n..." for the given values (in the order of `gains`).
std::string gains_yaml(const std::string& controller, const std::vector<GainSpec>& gains,
                       const std::vector<double>& values);

struct TuningPlan {
  ExperimentPlan experiments = ExperimentPlan::tuning();
  std::vector<double> tuning_impulses_ns = {1.5, 2.25};
  double tuning_speed_mps = 0.25;
  int iterations = 40;
};

// The objective of the file comment for a controller built from `yaml_path`.
double tuning_objective(const TuningPlan& plan, const ControllerFactory& controller,
                        const RunSettings& settings);

struct TuningResult {
  std::vector<GainSpec> gains;
  std::vector<double> values;
  double objective = 0;
  int evaluations = 0;
  std::string notes;  // what the method found (TL: K_u, P_u)
};

using Objective = std::function<double(const std::vector<double>&)>;

// The downhill simplex (Nelder-Mead) on box-clamped values; `iterations` simplex steps.
TuningResult nelder_mead(const std::vector<GainSpec>& gains, const Objective& objective, int iterations,
                         const std::function<void(int, double)>& progress = {});

// Tyreus-Luyben as in the file comment; `scratch_dir` holds the gains files of the trials.
TuningResult tyreus_luyben(const std::string& controller, const TuningPlan& plan, const RunSettings& settings,
                           const std::string& scratch_dir,
                           const std::function<void(const std::string&)>& progress = {});

}  // namespace naoloop::stability_experiments
