#include "motion/walk/closed_loop.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace naoloop::walk::testing {

WalkRequest walk_request(double forward_mps, double left_mps, double turn_rad_s) {
  WalkRequest r;
  r.mode = stability::MotionMode::kWalk;
  r.forward_mps = forward_mps;
  r.left_mps = left_mps;
  r.turn_rad_s = turn_rad_s;
  return r;
}

WalkRequest stand_request() { return WalkRequest{}; }

WalkRequest kick_request(WalkRequest::KickFoot foot) {
  WalkRequest r;
  r.mode = stability::MotionMode::kKick;
  r.kick_foot = foot;
  return r;
}

namespace {
double heading(const physics::GroundTruth& truth) {
  const Eigen::Vector3d x = truth.torso_in_world.rotation().col(0);
  return std::atan2(x.y(), x.x());
}
}  // namespace

ClosedLoopResult run_closed_loop(const std::vector<ScenarioPart>& scenario,
                                 const ClosedLoopOptions& options) {
  const physics::PhysicsConfig& config = options.physics;
  physics::PhysicsRobot robot(config);
  robot.reset(robot::standing_pose_rad());
  static const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  WalkEngine engine(model, options.parameters);
  const std::unique_ptr<stability::BalanceController> balance =
      stability::make_balance_controller(options.controller, options.balance_path);

  ClosedLoopResult result;
  double time_s = 0, walking_s = 0, last_heading = heading(robot.ground_truth());
  std::uint64_t walking_steps = 0, last_steps = 0;
  for (const ScenarioPart& part : scenario) {
    engine.request(part.request);
    const int cycles = static_cast<int>(std::lround(part.seconds / config.cycle_s));
    for (int c = 0; c < cycles; ++c) {
      const physics::SensorFrame s = robot.sensors();
      WalkSensors in;
      in.dt_s = config.cycle_s;
      in.joint_position_rad = s.position_rad;
      in.fsr_kg = s.fsr_kg;
      in.gyro_rad_s = s.gyro_rad_s;
      in.torso_roll_rad = s.torso_roll_rad;
      in.torso_pitch_rad = s.torso_pitch_rad;
      const WalkOutput out = engine.step(in, balance.get());
      physics::JointCommandFrame command;
      command.position_rad = out.position_rad;
      command.stiffness = out.stiffness;
      robot.set_command(command);
      robot.step_cycle();
      time_s += config.cycle_s;
      if (out.mode == stability::MotionMode::kWalk) {
        walking_s += config.cycle_s;
        walking_steps += out.step_count - last_steps;
      }
      last_steps = out.step_count;
      if (out.clamped_joints > 0) ++result.clamped_cycles;
      const physics::GroundTruth truth = robot.ground_truth();
      const Eigen::Vector3d up = truth.torso_in_world.rotation().col(2);
      result.max_tilt_rad = std::max(result.max_tilt_rad, std::acos(std::clamp(up.z(), -1.0, 1.0)));
      result.max_sole_height_m =
          std::max({result.max_sole_height_m, truth.left_sole_height_m, truth.right_sole_height_m});
      const double h = heading(truth);
      result.heading_change_rad += std::remainder(h - last_heading, 2 * M_PI);
      last_heading = h;
      if (truth.fallen && !result.fell) {
        result.fell = true;
        result.fell_at_s = time_s;
      }
      result.steps = out.step_count;
      if (options.on_cycle) options.on_cycle(time_s, s, out, truth);
    }
  }
  const physics::GroundTruth truth = robot.ground_truth();
  result.seconds = time_s;
  result.distance_m = truth.torso_in_world.translation().x();
  result.lateral_m = truth.torso_in_world.translation().y();
  result.mean_step_s = walking_steps > 0 ? walking_s / walking_steps : 0;
  return result;
}

}  // namespace naoloop::walk::testing
