#include "motion/stability_experiments/scenario_run.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <mutex>

#include "motion/physics/physics_robot.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::stability_experiments {
namespace {

double heading(const physics::GroundTruth& truth) {
  const Eigen::Vector3d x = truth.torso_in_world.rotation().col(0);
  return std::atan2(x.y(), x.x());
}

const kinematics::NaoModel& nao_model() {
  static const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  return model;
}

// Model generation and MuJoCo's parser are not documented as thread-safe: one robot is built at a time.
std::mutex& construction_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

walk::WalkRequest walk_request(double forward_mps) {
  walk::WalkRequest r;
  r.mode = stability::MotionMode::kWalk;
  r.forward_mps = forward_mps;
  return r;
}

walk::WalkRequest stand_request() { return walk::WalkRequest{}; }

walk::WalkRequest kick_request(walk::WalkRequest::KickFoot foot) {
  walk::WalkRequest r;
  r.mode = stability::MotionMode::kKick;
  r.kick_foot = foot;
  return r;
}

ControllerFactory named_controller(const std::string& name, const std::string& balance_path) {
  stability::make_balance_controller(name, balance_path);  // validates the name and the file now
  return [name, balance_path] { return stability::make_balance_controller(name, balance_path); };
}

double scenario_seconds(const Scenario& scenario) {
  double total = 0;
  for (const ScenarioPart& part : scenario.parts) total += part.seconds;
  return total;
}

std::shared_ptr<const kinematics::NaoModel> robot_model_of(const RunSettings& settings) {
  if (settings.urdf_path.empty()) return {std::shared_ptr<const kinematics::NaoModel>{}, &nao_model()};
  return std::make_shared<const kinematics::NaoModel>(kinematics::NaoModel::load(settings.urdf_path));
}

RunMetrics run_scenario(const Scenario& scenario, const ControllerFactory& controller,
                        const RunSettings& settings, Trace* trace, const CycleObserver& observer) {
  physics::PhysicsConfig config;
  config.cycle_s = settings.cycle_s;
  config.seed = settings.seed;
  config.floor_pitch_deg = scenario.floor_pitch_deg;
  config.urdf_path = settings.urdf_path;
  config.masses_path = settings.masses_path;
  std::unique_ptr<physics::PhysicsRobot> robot;
  const std::shared_ptr<const kinematics::NaoModel> model = robot_model_of(settings);
  {
    const std::lock_guard<std::mutex> lock(construction_mutex());
    robot = std::make_unique<physics::PhysicsRobot>(config);
  }
  robot->reset(robot::standing_pose_rad());
  const std::unique_ptr<walk::WalkingEngine> engine =
      walk_engines::make_walking_engine(settings.engine, *model, settings.engines);
  const std::unique_ptr<stability::BalanceController> balance = controller();

  std::vector<double> window_error;
  std::vector<bool> pushed(scenario.pushes.size(), false);
  bool fell = false;
  double fell_at_s = -1, time_s = 0, heading_change = 0, last_heading = heading(robot->ground_truth());
  const double cycle_s = settings.cycle_s;
  for (const ScenarioPart& part : scenario.parts) {
    engine->request(part.request);
    const long cycles = std::lround(part.seconds / cycle_s);
    for (long c = 0; c < cycles && !(fell && settings.stop_at_fall); ++c) {
      for (std::size_t p = 0; p < scenario.pushes.size(); ++p) {
        if (!pushed[p] && time_s + 1e-9 >= scenario.pushes[p].at_s) {
          robot->push(scenario.pushes[p].body, scenario.pushes[p].force_n, scenario.pushes[p].duration_s);
          pushed[p] = true;
        }
      }
      const physics::SensorFrame s = robot->sensors();
      walk::WalkSensors in;
      in.dt_s = cycle_s;
      in.joint_position_rad = s.position_rad;
      in.fsr_kg = s.fsr_kg;
      in.gyro_rad_s = s.gyro_rad_s;
      in.torso_roll_rad = s.torso_roll_rad;
      in.torso_pitch_rad = s.torso_pitch_rad;
      const walk::WalkOutput out = engine->step(in, balance.get());
      physics::JointCommandFrame command;
      command.position_rad = out.position_rad;
      command.stiffness = out.stiffness;
      robot->set_command(command);

      const bool pitch = scenario.axis == Axis::kPitch;
      const double angle = pitch ? s.torso_pitch_rad : s.torso_roll_rad;
      const double reference = pitch ? out.reference_pitch_rad : out.reference_roll_rad;
      if (trace != nullptr) {
        trace->time_s.push_back(time_s);
        trace->angle_rad.push_back(angle);
        trace->reference_rad.push_back(reference);
      }
      if (time_s + 1e-9 >= scenario.window_start_s) window_error.push_back(angle - reference);

      robot->step_cycle();
      time_s += cycle_s;
      const physics::GroundTruth truth = robot->ground_truth();  // the judge's view only
      if (observer) observer(time_s, in, out, truth);
      const double h = heading(truth);
      heading_change += std::remainder(h - last_heading, 2 * M_PI);
      last_heading = h;
      if (!fell && (truth.fallen || std::abs(heading_change) > scenario.max_heading_change_rad)) {
        fell = true;
        fell_at_s = time_s;
      }
    }
  }
  const double window_s = std::max(0.0, scenario_seconds(scenario) - scenario.window_start_s);
  RunMetrics m = metrics_of(window_error, cycle_s, scenario.settle_band_rad, fell, window_s);
  m.fell_at_s = fell_at_s;
  m.distance_m = robot->ground_truth().torso_in_world.translation().x();
  m.heading_change_rad = heading_change;
  return m;
}

}  // namespace naoloop::stability_experiments
