#include "motion/physics/mjcf_generator.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "motion/physics/collision_shapes.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"

namespace naoloop::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Shortest text that reads back as the same double.
std::string num(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

struct BodyPlace {
  std::string body;  // the body the link belongs to
  kinematics::Transformd T_body_link;
};

// The body a link belongs to: up through fixed joints until a movable joint's child or the torso.
BodyPlace place_of(const kinematics::RobotModel& model, const std::string& link) {
  BodyPlace place{link, kinematics::Transformd()};
  std::string current = link;
  while (current != kTorsoBody) {
    const kinematics::JointInfo* joint = model.parent_joint(current);
    if (joint == nullptr) throw util::InputError(model.source(), "link " + link, "is not below the torso");
    if (joint->movable()) break;
    place.T_body_link = joint->origin * place.T_body_link;
    current = joint->parent_link;
  }
  place.body = current;
  return place;
}

struct Generator {
  const PhysicsConfig& config;
  const kinematics::RobotModel& model;
  const LinkMasses& masses;
  const ServoParameters& servo;
  const MjcfScene& scene;
  std::map<std::string, std::vector<const kinematics::JointInfo*>> children;  // body -> movable joints
  std::vector<const kinematics::JointInfo*> movable;
  std::ostringstream out;
  MjcfRobot current;  // the robot being written

  std::string named(const std::string& name) const { return current.prefix + name; }

  const JointServo& servo_of(const kinematics::JointInfo& joint) const {
    const std::string& name = joint.mimic ? joint.mimic->master : joint.name;
    const auto index = robot::joint_index(name);
    if (!index) {
      throw util::InputError(model.source(), "joint " + joint.name, "is not one of the NAO's 25 wire joints");
    }
    return servo.joints[*index];
  }

  void inertial(const std::string& link, const std::string& indent) {
    const auto found = masses.links.find(link);
    if (found == masses.links.end()) {
      throw util::InputError(masses.source, "links." + link, "missing: every moving link needs its mass");
    }
    const LinkInertial& in = found->second;
    const Eigen::Matrix3d& I = in.inertia_kg_m2;
    out << indent << "<inertial pos=\"" << vec(in.com_m) << "\" mass=\"" << num(in.mass_kg)
        << "\" fullinertia=\"" << num(I(0, 0)) << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " "
        << num(I(0, 1)) << " " << num(I(0, 2)) << " " << num(I(1, 2)) << "\"/>\n";
  }

  void sites(const std::string& body, const std::string& indent) {
    static const std::map<std::string, std::string> kSites = {
        {"l_sole", "l_sole"},
        {"r_sole", "r_sole"},
        {"ImuTorsoGyrometer_frame", "imu_gyro"},
        {"ImuTorsoAccelerometer_frame", "imu_accelerometer"},
    };
    for (const auto& [link, site] : kSites) {
      if (!model.has_link(link)) throw util::InputError(model.source(), "link " + link, "missing");
      const BodyPlace place = place_of(model, link);
      if (place.body != body) continue;
      out << indent << "<site name=\"" << named(site) << "\" pos=\"" << vec(place.T_body_link.translation)
          << "\" quat=\"" << quat(Eigen::Quaterniond(place.T_body_link.rotation)) << "\" size=\"0.005\"/>\n";
    }
  }

  void body(const std::string& link, const kinematics::JointInfo* joint, const std::string& indent) {
    const std::string inner = indent + "  ";
    if (joint == nullptr) {
      out << indent << "<body name=\"" << named(link) << "\" pos=\"0 0 0.35\">\n";
      out << inner << "<freejoint name=\"" << named(kRootJoint) << "\"/>\n";
    } else {
      const BodyPlace parent = place_of(model, joint->parent_link);
      const kinematics::Transformd T = parent.T_body_link * joint->origin;
      out << indent << "<body name=\"" << named(link) << "\" pos=\"" << vec(T.translation) << "\" quat=\""
          << quat(Eigen::Quaterniond(T.rotation)) << "\">\n";
      if (joint->type != kinematics::JointType::kRevolute) {
        throw util::InputError(model.source(), "joint " + joint->name,
                               "must be revolute for the physics model");
      }
      if (!joint->has_limits) throw util::InputError(model.source(), "joint " + joint->name, "has no limits");
      const JointServo& s = servo_of(*joint);
      out << inner << "<joint name=\"" << named(joint->name) << "\" type=\"hinge\" axis=\""
          << vec(joint->axis) << "\" limited=\"true\" range=\"" << num(joint->lower) << " "
          << num(joint->upper) << "\" armature=\"" << num(s.armature_kg_m2) << "\" damping=\""
          << num(s.passive_damping_nm_s_per_rad) << "\" frictionloss=\"" << num(s.friction_nm) << "\"/>\n";
    }
    inertial(link, inner);
    out << collision_geoms(link, inner, current.geom_class, current.prefix);
    sites(link, inner);
    for (const kinematics::JointInfo* child : children[link]) body(child->child_link, child, inner);
    out << indent << "</body>\n";
  }

  void check_masses() {
    if (!model.has_link(kTorsoBody)) throw util::InputError(model.source(), "link torso", "missing");
    for (const std::string& name : model.movable_joints()) {
      const kinematics::JointInfo& joint = model.joint(name);
      movable.push_back(&joint);
      children[place_of(model, joint.parent_link).body].push_back(&joint);
    }
    for (const auto& [link, inertial] : masses.links) {
      const std::string& name = link;  // a lambda cannot capture a structured binding in C++17
      const bool is_body =
          name == kTorsoBody ||
          std::any_of(movable.begin(), movable.end(), [&](const auto* j) { return j->child_link == name; });
      if (!is_body) {
        throw util::InputError(
            masses.source, "links." + link,
            "is not a moving link of " + model.source() + " (torso or a movable joint's child)");
      }
    }
  }

  void header() {
    out << "<mujoco model=\"naoloop_nao\">\n"
        << "  <!-- Generated by naoloop::physics::generate_mjcf from " << model.source() << ", "
        << masses.source << " and " << servo.source << ". -->\n"
        << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\"/>\n"
        << "  <option timestep=\"" << num(config.timestep_s) << "\" integrator=\"Euler\" gravity=\"0 0 "
        << num(-kGravityM_S2) << "\" cone=\"pyramidal\" impratio=\"10\"/>\n"
        << "  <size njmax=\"" << scene.njmax << "\" nconmax=\"" << scene.nconmax << "\"/>\n"
        << "  <default>\n"
        << "    <geom contype=\"2\" conaffinity=\"1\" condim=\"3\" friction=\"1 0.005 0.0001\"/>\n"
        << "    <default class=\"robot\">\n"
        << "      <geom contype=\"2\" conaffinity=\"1\" rgba=\"0.8 0.8 0.8 1\"/>\n"
        << "    </default>\n"
        << scene.defaults_xml << "  </default>\n";
  }

  void worldbody() {
    out << "  <worldbody>\n"
        << "    <geom name=\"" << kFloorGeom << "\" type=\"plane\" size=\"" << num(scene.floor_half_length_m)
        << " " << num(scene.floor_half_width_m) << " 0.1\" quat=\"" << quat(floor_rotation(config))
        << "\" contype=\"" << scene.floor_contype << "\" conaffinity=\"" << scene.floor_conaffinity
        << "\" friction=\"1 0.005 0.0001\"/>\n";
    for (const MjcfRobot& r : scene.robots) {
      current = r;
      body(kTorsoBody, nullptr, "    ");
    }
    out << scene.worldbody_xml << "  </worldbody>\n";
  }

  void equality() {
    out << "  <equality>\n";
    for (const MjcfRobot& r : scene.robots) {
      current = r;
      for (const kinematics::JointInfo* joint : movable) {
        if (!joint->mimic) continue;
        out << "    <joint name=\"" << named(joint->name) << "_coupling\" joint1=\"" << named(joint->name)
            << "\" joint2=\"" << named(joint->mimic->master) << "\" polycoef=\"" << num(joint->mimic->offset)
            << " " << num(joint->mimic->multiplier) << " 0 0 0\" solref=\"" << num(2.0 * config.timestep_s)
            << " 1\"/>\n";
      }
    }
    out << "  </equality>\n";
  }

  void actuators_and_sensors() {
    out << "  <actuator>\n";
    for (const MjcfRobot& r : scene.robots) {
      current = r;
      for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
        const std::string name(robot::kJointNames[i]);
        if (!model.has_joint(name)) throw util::InputError(model.source(), "joint " + name, "missing");
        // No control range: ServoModel clamps the motor's torque (its explicit part may exceed the limit
        // by the implicit damping it offsets).
        out << "    <motor name=\"" << named(name) << "\" joint=\"" << named(name)
            << "\" ctrllimited=\"false\"/>\n";
      }
    }
    out << "  </actuator>\n";
    out << "  <sensor>\n";
    for (const MjcfRobot& r : scene.robots) {
      current = r;
      out << "    <gyro name=\"" << named(kGyroSensor) << "\" site=\"" << named("imu_gyro") << "\"/>\n"
          << "    <accelerometer name=\"" << named(kAccelerometerSensor) << "\" site=\""
          << named("imu_accelerometer") << "\"/>\n";
    }
    out << "  </sensor>\n"
        << "</mujoco>\n";
  }

  std::string run() {
    if (scene.robots.empty()) throw std::invalid_argument("generate_mjcf: a scene without a robot");
    check_masses();
    header();
    worldbody();
    equality();
    actuators_and_sensors();
    return out.str();
  }
};

}  // namespace

Eigen::Quaterniond floor_rotation(const PhysicsConfig& config) {
  const double pitch = config.floor_pitch_deg * kPi / 180.0;
  const double roll = config.floor_roll_deg * kPi / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

std::vector<std::string> body_links(const kinematics::RobotModel& model) {
  std::vector<std::string> links = {kTorsoBody};
  for (const std::string& name : model.movable_joints()) links.push_back(model.joint(name).child_link);
  return links;
}

std::string generate_mjcf(const PhysicsConfig& config, const kinematics::RobotModel& model,
                          const LinkMasses& masses, const ServoParameters& servo) {
  return generate_mjcf(config, model, masses, servo, MjcfScene{});
}

std::string generate_mjcf(const PhysicsConfig& config, const kinematics::RobotModel& model,
                          const LinkMasses& masses, const ServoParameters& servo, const MjcfScene& scene) {
  validate(config);
  Generator generator{config, model, masses, servo, scene, {}, {}, {}, {}};
  return generator.run();
}

std::string generate_mjcf(const PhysicsConfig& config) {
  const std::string urdf = urdf_path_of(config);
  kinematics::RobotModel model = [&] {
    try {
      return kinematics::RobotModel::from_urdf_file(urdf);
    } catch (const std::runtime_error& e) {
      throw util::InputError(urdf, "", e.what());
    }
  }();
  return generate_mjcf(config, model, load_link_masses(masses_path_of(config)),
                       load_servo_parameters(servo_path_of(config)));
}

}  // namespace naoloop::physics
