// One MuJoCo world of a match: our N NAOs (1..5), the opponents if any (standing, or walking towards
// the ball: walking_opponents.h), and the ball on the field's floor, stepped together in lockstep.
//
// Each robot is a physics::NaoBody (common/motion/physics/nao_body.h): its own servos, sensor model and
// seeded noise (robot k: seed + k), exactly as PhysicsRobot runs one NAO. One step_cycle() advances
// every robot one robot cycle (12 ms): each robot's latest command applied, the physics stepped
// (cycle_s / timestep_s steps; before each, every walker takes its step from the ball's place and
// its pose is set on its mocap body, so it pushes what it meets), every robot's sensors read. Same config and
// the same commands give the same world, bit for bit.
//
// Frames: match_world_config.h's field frame (the world's): origin at the centre spot, x towards the
// opponent goal, y left, z up. Sensor frames are each robot's own (physics/frames.h: torso frame).
// The truth (truth()) is THE JUDGE'S ONLY: never given to a robot's software.
//
// At construction (and reset()) every robot is put down in the standing pose at its pose, stiff,
// holding that pose; the world settles for 1 s (the robots' inertial boards converge, the contacts take
// the weight; the opponents stand at their start poses), then the clock starts at 0 with the ball at
// rest at its place.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "motion/match_world/match_world_config.h"
#include "motion/physics/frames.h"

namespace naoloop::match_world {

struct BallTruth {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // centre, field frame
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
};

struct WorldTruth {  // THE JUDGE'S ONLY
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  std::vector<physics::GroundTruth> robots;  // torso_in_world in the field frame
  // Each robot's true joint angles (wire order): with the torso, where its cameras look from (the
  // cameras' renderer, like services/robot/sensing/physics_backend's, takes HeadYaw and HeadPitch).
  std::vector<physics::JointArray> joint_positions_rad;
  BallTruth ball;
  // Contacts this cycle between the bodies of two different players (ours or opponents): how many,
  // and the deepest overlap of their shapes (MuJoCo's contact distance, 0 when none overlaps).
  int player_contacts = 0;
  double deepest_player_overlap_m = 0.0;
  int ball_contacts_with_players = 0;  // the ball touching a robot or an opponent this cycle
  std::vector<FieldPose> opponents;    // each opponent's pose now (kWalking: where it has walked)
};

class MatchWorld {
 public:
  // Builds the model from the config's files (util::InputError for a bad config or file) and puts the
  // robots down (see above).
  explicit MatchWorld(const MatchWorldConfig& config);
  ~MatchWorld();
  MatchWorld(const MatchWorld&) = delete;
  MatchWorld& operator=(const MatchWorld&) = delete;

  void reset();  // as at construction
  int robot_count() const;
  // Robot k's command from the next step_cycle() on (clamped as PhysicsRobot::set_command).
  void set_command(int robot, const physics::JointCommandFrame& command);
  void step_cycle();
  const physics::SensorFrame& sensors(int robot) const;  // at the end of the last cycle
  std::uint64_t cycle() const;
  double time_s() const;

  // The test rig's and the judge's:
  WorldTruth truth() const;
  // Puts the ball at (x, y) on the floor rolling with this horizontal velocity (spinning as it rolls).
  void roll_ball(double x_m, double y_m, const Eigen::Vector2d& velocity_m_s);
  // The referee's hands: robot k carried and set down standing at `pose` (the NAO's standing pose, at
  // rest, servos holding it), as a penalised robot is put on the touchline.
  void carry_robot(int robot, const FieldPose& pose);
  // A push on robot k's body ("torso" or a moving link), world-frame force at its centre of mass.
  void push(int robot, const std::string& body, const Eigen::Vector3d& force_n, double duration_s);
  // Each opponent's pose now (empty for kNone): kStatic where it stands, kWalking where it has walked.
  const std::vector<FieldPose>& opponent_poses() const;
  const MatchWorldConfig& config() const;
  const std::string& mjcf() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naoloop::match_world
