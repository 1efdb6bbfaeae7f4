// Test support: the walking engine and a balance controller driving the physics-simulated NAO in one
// process, cycle by cycle (no DDS): sensors -> WalkEngine::step -> joint command -> physics cycle. The
// test rig's ground truth says whether the robot fell and how far it went.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motion/physics/physics_robot.h"
#include "motion/stability/balance_controller.h"
#include "motion/walk/walk_engine.h"

namespace naoloop::walk::testing {

struct ScenarioPart {  // a request held for a while
  WalkRequest request;
  double seconds = 0;
};

struct ClosedLoopResult {
  bool fell = false;
  double fell_at_s = -1;
  double seconds = 0;             // simulated
  double distance_m = 0;          // torso x in the world at the end (forward over the ground)
  double lateral_m = 0;           // torso y at the end
  double heading_change_rad = 0;  // accumulated (unwrapped) torso heading change
  double max_tilt_rad = 0;        // largest torso tilt from upright
  std::uint64_t steps = 0;
  double mean_step_s = 0;        // mean step duration while walking
  double max_sole_height_m = 0;  // highest sole above the floor (ground truth)
  int clamped_cycles = 0;        // cycles where a joint target hit its limit
};

struct ClosedLoopOptions {
  std::string controller = "none";
  std::string balance_path;  // empty: config/motion/balance.yaml
  WalkParameters parameters = load_walk_parameters();
  physics::PhysicsConfig physics;
  // Called after every cycle (traces in tools).
  std::function<void(double time_s, const physics::SensorFrame&, const WalkOutput&,
                     const physics::GroundTruth&)>
      on_cycle;
};

ClosedLoopResult run_closed_loop(const std::vector<ScenarioPart>& scenario, const ClosedLoopOptions& options);

WalkRequest walk_request(double forward_mps, double left_mps = 0, double turn_rad_s = 0);
WalkRequest stand_request();
WalkRequest kick_request(WalkRequest::KickFoot foot);

}  // namespace naoloop::walk::testing
