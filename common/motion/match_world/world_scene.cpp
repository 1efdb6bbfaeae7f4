#include "motion/match_world/world_scene.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "motion/physics/link_masses.h"
#include "motion/physics/mjcf_generator.h"
#include "motion/physics/servo_parameters.h"
#include "platform/kinematics/robot_model.h"
#include "platform/util/input_error.h"

namespace naoloop::match_world {
namespace {

constexpr int kFloorBit = 1 << 0;
constexpr int kBallBit = 1 << 1;
constexpr int kOpponentBit = 1 << 2;
constexpr int robot_bit(int robot) { return 1 << (3 + robot); }

// A standing NAO's outline as an obstacle: 0.16 x 0.30 m, 0.58 m tall.
constexpr double kObstacleHalfX = 0.08, kObstacleHalfY = 0.15, kObstacleHalfZ = 0.29;

std::string num(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

int all_robot_bits(int robots) {
  int bits = 0;
  for (int k = 0; k < robots; ++k) bits |= robot_bit(k);
  return bits;
}

std::string robot_classes(int robots) {
  std::ostringstream out;
  for (int k = 0; k < robots; ++k) {
    const int affinity = kFloorBit | kBallBit | kOpponentBit | (all_robot_bits(robots) & ~robot_bit(k));
    out << "    <default class=\"robot_r" << k + 1 << "\">\n"
        << "      <geom contype=\"" << robot_bit(k) << "\" conaffinity=\"" << affinity
        << "\" rgba=\"0.2 0.4 0.9 1\"/>\n"
        << "    </default>\n";
  }
  return out.str();
}

std::string ball_body(const MatchWorldConfig& config) {
  const BallParameters& b = config.ball;
  const double r = 0.5 * b.diameter_m;
  const double inertia = 2.0 / 3.0 * b.mass_kg * r * r;  // a thin-walled sphere
  const int robots = static_cast<int>(config.robots.size());
  std::ostringstream out;
  out << "    <body name=\"" << kBallBody << "\" pos=\"" << num(config.ball_x_m) << " "
      << num(config.ball_y_m) << " " << num(r) << "\">\n"
      << "      <freejoint name=\"" << kBallJoint << "\"/>\n"
      << "      <inertial pos=\"0 0 0\" mass=\"" << num(b.mass_kg) << "\" diaginertia=\"" << num(inertia)
      << " " << num(inertia) << " " << num(inertia) << "\"/>\n"
      << "      <geom name=\"" << kBallBody << "\" type=\"sphere\" size=\"" << num(r) << "\" contype=\""
      << kBallBit << "\" conaffinity=\"" << (kFloorBit | kOpponentBit | all_robot_bits(robots))
      << "\" condim=\"6\" friction=\"" << num(b.sliding_friction) << " 0.005 " << num(b.rolling_friction_m)
      << "\" rgba=\"1 1 1 1\"/>\n"
      << "    </body>\n";
  return out.str();
}

std::string opponent_bodies(const MatchWorldConfig& config) {
  const std::vector<FieldPose> poses = opponent_poses_of(config);
  const int robots = static_cast<int>(config.robots.size());
  // A walker is a mocap body: no joint, no dynamics; the world sets its pose every step.
  const char* mocap = config.opponents == Opponents::kWalking ? " mocap=\"true\"" : "";
  std::ostringstream out;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    out << "    <body name=\"o" << k + 1 << "\" pos=\"" << num(poses[k].x_m) << " " << num(poses[k].y_m)
        << " 0\" euler=\"0 0 " << num(poses[k].heading_rad) << "\"" << mocap << ">\n"
        << "      <geom type=\"box\" pos=\"0 0 " << num(kObstacleHalfZ) << "\" size=\"" << num(kObstacleHalfX)
        << " " << num(kObstacleHalfY) << " " << num(kObstacleHalfZ) << "\" contype=\"" << kOpponentBit
        << "\" conaffinity=\"" << (kBallBit | all_robot_bits(robots)) << "\" rgba=\"0.9 0.2 0.2 1\"/>\n"
        << "    </body>\n";
  }
  return out.str();
}

physics::MjcfScene scene_of(const MatchWorldConfig& config) {
  const int robots = static_cast<int>(config.robots.size());
  physics::MjcfScene scene;
  scene.robots.clear();
  for (int k = 0; k < robots; ++k)
    scene.robots.push_back({robot_prefix(k), "robot_r" + std::to_string(k + 1)});
  scene.defaults_xml = robot_classes(robots);
  scene.worldbody_xml = ball_body(config) + opponent_bodies(config);
  scene.floor_half_length_m = 0.5 * kCarpetLengthM;
  scene.floor_half_width_m = 0.5 * kCarpetWidthM;
  scene.floor_contype = kFloorBit;
  scene.floor_conaffinity = kBallBit | all_robot_bits(robots);
  // MuJoCo 2.2's arenas are fixed: the single robot's, per robot, and the ball's and the robots'
  // contacts with each other.
  scene.njmax = 800 * (robots + 1);
  scene.nconmax = 200 * (robots + 1);
  return scene;
}

kinematics::RobotModel load_urdf(const std::string& urdf) {
  try {
    return kinematics::RobotModel::from_urdf_file(urdf);
  } catch (const std::runtime_error& e) {
    throw util::InputError(urdf, "", e.what());
  }
}

}  // namespace

std::string robot_prefix(int robot) { return "r" + std::to_string(robot + 1) + "/"; }

std::string generate_world_mjcf(const MatchWorldConfig& config) {
  validate(config);
  const physics::PhysicsConfig& p = config.physics;
  return physics::generate_mjcf(p, load_urdf(physics::urdf_path_of(p)),
                                physics::load_link_masses(physics::masses_path_of(p)),
                                physics::load_servo_parameters(physics::servo_path_of(p)), scene_of(config));
}

}  // namespace naoloop::match_world
