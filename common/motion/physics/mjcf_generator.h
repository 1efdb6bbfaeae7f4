// The MJCF (MuJoCo XML) model of the NAO, generated from the project's URDF and the masses and
// servo files.
//
// Bodies: the torso (free joint: the floating base) and one body per moving link of the URDF, named
// as the link; each body's frame is its URDF link frame, so joint origins, axes and limits are the
// URDF's. Links fixed to a body (soles, IMU frames) become sites of that body.
// Joints: one hinge per revolute URDF joint, named as the joint, with the URDF limits; the servo
// file's armature, passive damping and friction. A mimic joint (RHipYawPitch) is tied to its master
// by an equality constraint (q_mimic = offset + multiplier * q_master): the NAO's one HipYawPitch
// motor drives both hips.
// Actuators: one torque motor per wire joint (common/platform/robot/nao_joints.h), named as the joint; the
// torque is computed (and limited) by ServoModel every step, its damping part as joint damping.
// Sensors: gyro at site imu_gyro, accelerometer at site imu_accelerometer (torso IMU frames).
// Floor: plane "floor" through the world origin, tilted by floor_pitch_deg / floor_roll_deg:
//   R_floor = Rot_y(-pitch) * Rot_x(roll), so positive pitch rises along +x, positive roll along +y.
// Several robots (MjcfScene): each robot's bodies, joints, geoms, sites, actuators and sensors carry its
// name prefix ("r1/torso", "r1/HeadYaw", "r1/l_foot", "r1/imu_gyro"); its geoms are of its default
// class (the scene's defaults_xml defines it: which other geoms they touch). One robot alone has the
// prefix "" and the class "robot": its geoms touch the floor only.
// Options: the config's timestep, semi-implicit Euler (damping integrated implicitly), gravity
// kGravityM_S2, pyramidal friction cones.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "motion/physics/link_masses.h"
#include "motion/physics/physics_config.h"
#include "motion/physics/servo_parameters.h"
#include "platform/kinematics/robot_model.h"

namespace naoloop::physics {

inline constexpr const char* kTorsoBody = "torso";
inline constexpr const char* kRootJoint = "root";
inline constexpr const char* kGyroSensor = "imu_gyro";
inline constexpr const char* kAccelerometerSensor = "imu_accelerometer";

struct MjcfRobot {
  std::string prefix;                // "" for a robot alone in its model
  std::string geom_class = "robot";  // the default class of its collision geoms
};

// What a model holds besides its robots' bodies (the defaults: one robot alone on the floor).
struct MjcfScene {
  std::vector<MjcfRobot> robots = {MjcfRobot{}};
  std::string defaults_xml;           // more <default class=...> elements (inside <default>), 4 spaces in
  std::string worldbody_xml;          // more bodies and geoms of the world (a ball, obstacles), 4 spaces in
  double floor_half_length_m = 20.0;  // the plane's drawn size (MuJoCo's planes are infinite to contacts)
  double floor_half_width_m = 20.0;
  int floor_contype = 1;
  int floor_conaffinity = 2;
  int njmax = 800;  // MuJoCo 2.2's fixed arena: constraint rows and contacts
  int nconmax = 200;
};

// Loads the config's files; throws util::InputError naming the file and field for bad input.
std::string generate_mjcf(const PhysicsConfig& config);

// The same from already-loaded parts.
std::string generate_mjcf(const PhysicsConfig& config, const kinematics::RobotModel& model,
                          const LinkMasses& masses, const ServoParameters& servo);

// Several robots (and what else the scene holds) in one model.
std::string generate_mjcf(const PhysicsConfig& config, const kinematics::RobotModel& model,
                          const LinkMasses& masses, const ServoParameters& servo, const MjcfScene& scene);

// The floor's orientation in the world (see above).
Eigen::Quaterniond floor_rotation(const PhysicsConfig& config);

// The URDF links that become bodies: "torso" and every child of a movable joint.
std::vector<std::string> body_links(const kinematics::RobotModel& model);

}  // namespace naoloop::physics
