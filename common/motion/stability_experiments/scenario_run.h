// One experiment run: the walking engine and a balance controller driving the physics-simulated NAO in
// one process, lockstep, cycle by cycle (sensors -> WalkEngine::step -> joint command -> physics cycle),
// with scripted pushes. Same scenario, controller and seed: the same run, bit for bit.
//
// The controller sees only what the robot measures (through the walking engine); the ground truth
// (fallen, torso pose) is read by the judge alone. Frames: world x forward along the initial heading,
// z up (physics/frames.h); push forces are world-frame newtons on the torso's centre of mass.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "motion/physics/frames.h"
#include "motion/stability/balance_controller.h"
#include "motion/stability_experiments/run_metrics.h"
#include "motion/walk/walk_engine.h"
#include "motion/walk/walk_parameters.h"
#include "motion/walk_engines/engine_factory.h"

namespace naoloop::stability_experiments {

struct ScenarioPart {  // a request held for a while
  walk::WalkRequest request;
  double seconds = 0;
};

struct Push {  // applied at the first cycle starting at or after at_s (simulated time)
  double at_s = 0;
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  double duration_s = 0.1;
  std::string body = "torso";
};

enum class Axis { kPitch, kRoll };  // the torso angle an experiment judges: AngleY or AngleX

struct Scenario {
  std::string name;
  std::vector<ScenarioPart> parts;
  std::vector<Push> pushes;
  double floor_pitch_deg = 0;  // positive = uphill along +x
  Axis axis = Axis::kPitch;
  double window_start_s = 0;            // the metrics' window: from here to the end
  double settle_band_rad = 0.05;        // |measured - reference| inside this band counts as settled
  double max_heading_change_rad = 1e9;  // a run turning further than this counts as fallen (speed walks)
};

struct RunSettings {
  double cycle_s = 0.01;  // the report's 10 ms frames
  std::uint64_t seed = 1;
  std::string engine = "walk2014";         // the walking engine by name (walk_engines/engine_factory.h)
  walk_engines::EngineParameters engines;  // both engines' parameters (walk.yaml, preview_walk.yaml)
  bool stop_at_fall = true;                // end the run at the fall (the metrics need nothing after it)
  // The robot: its URDF (the engine's kinematics and the physics model) and mass table (the physics);
  // empty: config/robots/nao.urdf and nao_masses.yaml.
  std::string urdf_path, masses_path;
};

// The robot model of `settings` (its URDF): the NAO's loaded once, another loaded for the caller.
std::shared_ptr<const kinematics::NaoModel> robot_model_of(const RunSettings& settings);

struct Trace {  // one entry per cycle
  std::vector<double> time_s, angle_rad, reference_rad;
};

using ControllerFactory = std::function<std::unique_ptr<stability::BalanceController>()>;

// A factory for a controller by name with its gains from balance_path (empty: config/motion/balance.yaml).
// Builds one controller at once, so a bad name or file throws util::InputError here.
ControllerFactory named_controller(const std::string& name, const std::string& balance_path = "");

double scenario_seconds(const Scenario& scenario);

// What a cycle of a run looked like (benchmarks' judges): the engine's sensors and output, and the
// simulator's ground truth after the cycle.
using CycleObserver = std::function<void(double time_s, const walk::WalkSensors& sensors,
                                         const walk::WalkOutput& out, const physics::GroundTruth& truth)>;

RunMetrics run_scenario(const Scenario& scenario, const ControllerFactory& controller,
                        const RunSettings& settings, Trace* trace = nullptr,
                        const CycleObserver& observer = {});

walk::WalkRequest walk_request(double forward_mps);
walk::WalkRequest stand_request();
walk::WalkRequest kick_request(walk::WalkRequest::KickFoot foot);

}  // namespace naoloop::stability_experiments
