#include "motion/physics/servo_parameters.h"

#include <map>

#include "platform/config/yaml_fields.h"

namespace naoloop::physics {
namespace {

JointServo read_group(const config::Fields& fields, const std::string& name) {
  fields.allow_only({"kp_nm_per_rad", "damping_nm_s_per_rad", "passive_damping_nm_s_per_rad", "friction_nm",
                     "armature_kg_m2", "torque_limit_nm", "speed_limit_rad_s", "torque_per_ampere_nm_per_a"});
  using config::Range;
  JointServo servo;
  servo.group = name;
  servo.kp_nm_per_rad = fields.number("kp_nm_per_rad", Range::positive(1000.0));
  servo.damping_nm_s_per_rad = fields.number("damping_nm_s_per_rad", Range::closed(0.0, 10.0));
  servo.passive_damping_nm_s_per_rad =
      fields.number("passive_damping_nm_s_per_rad", Range::closed(0.0, 10.0));
  servo.friction_nm = fields.number("friction_nm", Range::closed(0.0, 5.0));
  servo.armature_kg_m2 = fields.number("armature_kg_m2", Range::positive(1.0));
  servo.torque_limit_nm = fields.number("torque_limit_nm", Range::positive(100.0));
  servo.speed_limit_rad_s = fields.number("speed_limit_rad_s", Range::positive(100.0));
  servo.torque_per_ampere_nm_per_a = fields.number("torque_per_ampere_nm_per_a", Range::positive(100.0));
  return servo;
}

}  // namespace

ServoParameters load_servo_parameters(const std::string& path) {
  const config::YamlFile file = config::YamlFile::load(path);
  const config::Fields root = file.root();
  root.allow_only({"groups", "joints", "temperature"});
  ServoParameters parameters;
  parameters.source = path;

  std::map<std::string, JointServo> groups;
  const config::Fields group_fields = root.map("groups");
  for (const std::string& name : group_fields.keys()) groups[name] = read_group(group_fields.map(name), name);
  std::vector<std::string> group_names;
  for (const auto& [name, servo] : groups) group_names.push_back(name);

  const config::Fields joints = root.map("joints");
  std::vector<std::string> joint_names(robot::kJointNames.begin(), robot::kJointNames.end());
  joints.allow_only(joint_names);
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const std::string group = joints.choice(joint_names[i], group_names);
    parameters.joints[i] = groups.at(group);
  }

  const config::Fields temperature = root.map("temperature");
  temperature.allow_only({"ambient_c", "rise_k_per_a2", "time_constant_s"});
  parameters.temperature.ambient_c = temperature.number("ambient_c", config::Range::closed(-20.0, 80.0));
  parameters.temperature.rise_k_per_a2 =
      temperature.number("rise_k_per_a2", config::Range::closed(0.0, 1000.0));
  parameters.temperature.time_constant_s =
      temperature.number("time_constant_s", config::Range::positive(1e5));
  return parameters;
}

}  // namespace naoloop::physics
