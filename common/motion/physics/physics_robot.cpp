#include "motion/physics/physics_robot.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "motion/physics/collision_shapes.h"
#include "motion/physics/fsr_distribution.h"
#include "motion/physics/link_masses.h"
#include "motion/physics/sensor_model.h"
#include "motion/physics/sensor_parameters.h"
#include "motion/physics/servo_model.h"
#include "platform/util/input_error.h"

namespace naoloop::physics {
namespace {

// reset(): the robot settles on its feet this long before time 0, its inertial board running (so AngleX/Y
// have converged when the run starts).
constexpr double kSettleS = 1.0;

// MuJoCo's warnings go to stderr (its default also writes MUJOCO_LOG.TXT into the working directory);
// the run itself checks the warning counters after each step.
void warn_to_stderr(const char* message) { std::fprintf(stderr, "MuJoCo: %s\n", message); }

mjModel* compile(const std::string& xml) {
  mju_user_warning = warn_to_stderr;
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "naoloop_nao.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot hold the generated model in memory");
  }
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr)
    throw std::runtime_error(std::string("MuJoCo rejected the generated model: ") + error);
  return model;
}

int id_of(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::logic_error(std::string("generated model lacks ") + name);
  return id;
}

Eigen::Vector3d vec3(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Matrix3d mat3(const mjtNum* m) {
  Eigen::Matrix3d out;
  out << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return out;
}

struct Push {
  int body = 0;
  Eigen::Vector3d force_n;
  double end_time_s = 0.0;
};

}  // namespace

struct PhysicsRobot::Impl {
  PhysicsConfig config;
  ServoParameters servo;
  std::string mjcf;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<ServoModel> servos;
  std::array<int, robot::kNumJoints> qpos{}, dof{}, actuator{};
  std::array<std::pair<double, double>, robot::kNumJoints> range_rad{};
  int mimic_qpos = -1, mimic_dof = -1;  // RHipYawPitch
  int torso = 0, left_foot = 0, right_foot = 0, left_ankle = 0, right_ankle = 0;
  int gyro_adr = 0, accel_adr = 0;
  Eigen::Vector3d floor_normal = Eigen::Vector3d::UnitZ();
  SensorModel sensor_model;
  SensorFrame frame;
  std::uint64_t cycle = 0;
  std::vector<Push> pushes;

  Impl(const PhysicsConfig& c, ServoParameters s, SensorParameters sensors, std::string xml)
      : config(c),
        servo(s),
        mjcf(std::move(xml)),
        sensor_model(std::move(sensors), std::move(s), c.sensor_noise) {}

  ~Impl() {
    if (d != nullptr) mj_deleteData(d);
    if (m != nullptr) mj_deleteModel(m);
  }

  void physics_step() {
    mju_zero(d->xfrc_applied, 6 * m->nbody);
    for (const Push& push : pushes) {
      if (d->time < push.end_time_s) {
        for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * push.body + k] += push.force_n[k];
      }
    }
    const double dt = m->opt.timestep;
    for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
      d->ctrl[actuator[i]] = servos[i].step(d->qpos[qpos[i]], d->qvel[dof[i]], dt);
      m->dof_damping[dof[i]] =
          servos[i].parameters().passive_damping_nm_s_per_rad + servos[i].damping_nm_s_per_rad();
    }
    if (mimic_dof >= 0) {  // the one HipYawPitch motor damps both hips
      const ServoModel& master = servos[robot::index(robot::Joint::kLHipYawPitch)];
      m->dof_damping[mimic_dof] =
          master.parameters().passive_damping_nm_s_per_rad + master.damping_nm_s_per_rad();
    }
    mj_step(m, d);
    // MuJoCo resets the state silently when the accelerations blow up: never let a run go on from there.
    for (int warning : {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS}) {
      if (d->warning[warning].number > 0) {
        throw std::runtime_error("physics diverged at t = " + std::to_string(d->time) +
                                 " s (MuJoCo warning " + std::to_string(warning) + ")");
      }
    }
  }

  // The foot's contacts with anything, in its ankle frame.
  std::vector<FootContact> contacts_of(int geom, int ankle_body) const {
    std::vector<FootContact> out;
    const Eigen::Matrix3d R = mat3(d->xmat + 9 * ankle_body);
    const Eigen::Vector3d origin = vec3(d->xpos + 3 * ankle_body);
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& contact = d->contact[i];
      if (contact.geom1 != geom && contact.geom2 != geom) continue;
      mjtNum force[6];
      mj_contactForce(m, d, i, force);
      const Eigen::Vector3d normal = vec3(contact.frame);
      const Eigen::Vector3d point = R.transpose() * (vec3(contact.pos) - origin);
      out.push_back({point.head<2>(), force[0] * std::abs(normal.dot(R.col(2)))});
    }
    return out;
  }

  TrueReadings true_readings() const {
    TrueReadings r;
    for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
      r.position_rad[i] = d->qpos[qpos[i]];
      r.torque_nm[i] = servos[i].last_torque_nm();
      r.stiffness[i] = servos[i].stiffness();
    }
    for (int k = 0; k < 3; ++k) {
      r.gyro_rad_s[k] = d->sensordata[gyro_adr + k];
      r.accel_m_s2[k] = d->sensordata[accel_adr + k];
    }
    const std::array<double, 4> left = distribute_to_fsrs(Side::kLeft, contacts_of(left_foot, left_ankle));
    const std::array<double, 4> right =
        distribute_to_fsrs(Side::kRight, contacts_of(right_foot, right_ankle));
    std::copy(left.begin(), left.end(), r.fsr_kg.begin());
    std::copy(right.begin(), right.end(), r.fsr_kg.begin() + 4);
    return r;
  }

  // Lowest point of a box geom along the floor normal (the floor passes through the world origin).
  double lowest_above_floor(int geom) const {
    const Eigen::Vector3d center = vec3(d->geom_xpos + 3 * geom);
    const Eigen::Matrix3d R = mat3(d->geom_xmat + 9 * geom);
    const Eigen::Vector3d half = vec3(m->geom_size + 3 * geom);
    double lowest = 1e9;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d offset((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                                   (corner & 4 ? 1 : -1) * half.z());
      lowest = std::min(lowest, floor_normal.dot(center + R * offset));
    }
    return lowest;
  }

  void set_joints(const JointArray& joints_rad) {
    for (std::size_t i = 0; i < robot::kNumJoints; ++i) d->qpos[qpos[i]] = joints_rad[i];
    const int master = qpos[robot::index(robot::Joint::kLHipYawPitch)];
    if (mimic_qpos >= 0) d->qpos[mimic_qpos] = d->qpos[master];
  }
};

PhysicsRobot::PhysicsRobot(const PhysicsConfig& config) {
  validate(config);
  ServoParameters servo = load_servo_parameters(servo_path_of(config));
  SensorParameters sensors = load_sensor_parameters(sensors_path_of(config));
  const std::string urdf = urdf_path_of(config);
  const kinematics::RobotModel model = [&] {
    try {
      return kinematics::RobotModel::from_urdf_file(urdf);
    } catch (const std::runtime_error& e) {
      throw util::InputError(urdf, "", e.what());
    }
  }();
  std::string xml = generate_mjcf(config, model, load_link_masses(masses_path_of(config)), servo);
  impl_ = std::make_unique<Impl>(config, servo, std::move(sensors), std::move(xml));
  Impl& s = *impl_;
  s.m = compile(s.mjcf);
  s.d = mj_makeData(s.m);
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const std::string name(robot::kJointNames[i]);
    const int joint = id_of(s.m, mjOBJ_JOINT, name.c_str());
    s.qpos[i] = s.m->jnt_qposadr[joint];
    s.dof[i] = s.m->jnt_dofadr[joint];
    s.actuator[i] = id_of(s.m, mjOBJ_ACTUATOR, name.c_str());
    s.range_rad[i] = {s.m->jnt_range[2 * joint], s.m->jnt_range[2 * joint + 1]};
    s.servos.emplace_back(servo.joints[i]);
  }
  const int mimic = mj_name2id(s.m, mjOBJ_JOINT, std::string(robot::kHipYawPitchMirror).c_str());
  if (mimic >= 0) {
    s.mimic_qpos = s.m->jnt_qposadr[mimic];
    s.mimic_dof = s.m->jnt_dofadr[mimic];
  }
  s.torso = id_of(s.m, mjOBJ_BODY, kTorsoBody);
  s.left_foot = id_of(s.m, mjOBJ_GEOM, kLeftFootGeom);
  s.right_foot = id_of(s.m, mjOBJ_GEOM, kRightFootGeom);
  s.left_ankle = s.m->geom_bodyid[s.left_foot];
  s.right_ankle = s.m->geom_bodyid[s.right_foot];
  s.gyro_adr = s.m->sensor_adr[id_of(s.m, mjOBJ_SENSOR, kGyroSensor)];
  s.accel_adr = s.m->sensor_adr[id_of(s.m, mjOBJ_SENSOR, kAccelerometerSensor)];
  s.floor_normal = floor_rotation(config) * Eigen::Vector3d::UnitZ();
  reset(robot::standing_pose_rad());
}

PhysicsRobot::~PhysicsRobot() = default;

void PhysicsRobot::reset(const JointArray& joints_rad) {
  Impl& s = *impl_;
  mj_resetData(s.m, s.d);
  s.pushes.clear();
  s.set_joints(joints_rad);

  // Kinematics with the torso at the origin, upright: where the soles are in the torso frame.
  mjtNum* root = s.d->qpos + s.m->jnt_qposadr[id_of(s.m, mjOBJ_JOINT, kRootJoint)];
  root[0] = root[1] = root[2] = 0.0;
  root[3] = 1.0;
  root[4] = root[5] = root[6] = 0.0;
  mj_kinematics(s.m, s.d);
  const Eigen::Quaterniond left(mat3(s.d->geom_xmat + 9 * s.left_foot));
  const Eigen::Quaterniond right(mat3(s.d->geom_xmat + 9 * s.right_foot));
  const Eigen::Quaterniond sole_in_torso = left.slerp(0.5, right);
  // Torso orientation that lays the (mean) sole flat on the floor.
  const Eigen::Quaterniond torso_in_world =
      (floor_rotation(s.config) * sole_in_torso.conjugate()).normalized();
  const Eigen::Matrix3d R = torso_in_world.toRotationMatrix();
  double lowest = 1e9;
  for (int geom : {s.left_foot, s.right_foot}) {
    const Eigen::Vector3d center = vec3(s.d->geom_xpos + 3 * geom);
    const Eigen::Matrix3d G = mat3(s.d->geom_xmat + 9 * geom);
    const Eigen::Vector3d half = vec3(s.m->geom_size + 3 * geom);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d offset((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                                   (corner & 4 ? 1 : -1) * half.z());
      lowest = std::min(lowest, s.floor_normal.dot(R * (center + G * offset)));
    }
  }
  root[2] = -lowest / s.floor_normal.z();
  root[3] = torso_in_world.w();
  root[4] = torso_in_world.x();
  root[5] = torso_in_world.y();
  root[6] = torso_in_world.z();
  mj_forward(s.m, s.d);

  for (std::size_t i = 0; i < robot::kNumJoints; ++i) s.servos[i].reset(joints_rad[i]);
  // Let the contacts take the weight, so time 0 finds the robot standing at rest.
  s.sensor_model.reset(s.config.seed, s.true_readings());
  const int settle_cycles = static_cast<int>(std::lround(kSettleS / s.config.cycle_s));
  const int steps = steps_per_cycle(s.config);
  for (int k = 0; k < settle_cycles; ++k) {
    for (int step = 0; step < steps; ++step) s.physics_step();
    mj_forward(s.m, s.d);
    s.frame = s.sensor_model.update(s.true_readings(), s.config.cycle_s);
  }
  s.cycle = 0;
  s.frame.cycle = 0;
  s.frame.time_s = 0.0;
}

void PhysicsRobot::set_command(const JointCommandFrame& command) {
  Impl& s = *impl_;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    ServoModel& servo = s.servos[i];
    // As the motor board does: targets beyond the joint's range are clamped to it; a value that is not a
    // number keeps the joint's previous command.
    const double position =
        std::isfinite(command.position_rad[i])
            ? std::clamp(command.position_rad[i], s.range_rad[i].first, s.range_rad[i].second)
            : servo.command_rad();
    const double stiffness = std::isfinite(command.stiffness[i]) ? command.stiffness[i] : servo.stiffness();
    servo.set_command(position, stiffness);
  }
}

void PhysicsRobot::step_cycle() {
  Impl& s = *impl_;
  const int steps = steps_per_cycle(s.config);
  for (int k = 0; k < steps; ++k) s.physics_step();
  mj_forward(s.m, s.d);
  ++s.cycle;
  s.frame = s.sensor_model.update(s.true_readings(), s.config.cycle_s);
  s.frame.cycle = s.cycle;
  s.frame.time_s = static_cast<double>(s.cycle) * s.config.cycle_s;
}

SensorFrame PhysicsRobot::sensors() const { return impl_->frame; }

GroundTruth PhysicsRobot::ground_truth() const {
  const Impl& s = *impl_;
  GroundTruth truth;
  truth.torso_in_world.linear() = mat3(s.d->xmat + 9 * s.torso);
  truth.torso_in_world.translation() = vec3(s.d->xpos + 3 * s.torso);
  truth.com_in_world = vec3(s.d->subtree_com + 3 * s.torso);
  truth.left_sole_height_m = s.lowest_above_floor(s.left_foot);
  truth.right_sole_height_m = s.lowest_above_floor(s.right_foot);
  const double up = truth.torso_in_world.linear().col(2).z();  // cos(tilt from upright)
  const double height = s.floor_normal.dot(truth.torso_in_world.translation());
  truth.fallen = up < std::cos(45.0 * 3.14159265358979323846 / 180.0) || height < 0.15;
  return truth;
}

void PhysicsRobot::push(const std::string& body, const Eigen::Vector3d& force_n, double duration_s) {
  Impl& s = *impl_;
  const int id = mj_name2id(s.m, mjOBJ_BODY, body.c_str());
  if (id <= 0) throw util::InputError("push", "body", "unknown body '" + body + "' (torso or a moving link)");
  if (!(duration_s >= 0.0) || !force_n.allFinite()) {
    throw util::InputError("push", "force_n/duration_s", "must be finite, duration >= 0");
  }
  s.pushes.push_back({id, force_n, s.d->time + duration_s});
}

double PhysicsRobot::total_mass_kg() const { return mj_getTotalmass(impl_->m); }

const PhysicsConfig& PhysicsRobot::config() const { return impl_->config; }

const std::string& PhysicsRobot::mjcf() const { return impl_->mjcf; }

std::pair<double, double> PhysicsRobot::joint_range_rad(const std::string& joint) const {
  const int id = mj_name2id(impl_->m, mjOBJ_JOINT, joint.c_str());
  if (id < 0) throw std::invalid_argument("no joint " + joint);
  return {impl_->m->jnt_range[2 * id], impl_->m->jnt_range[2 * id + 1]};
}

JointArray PhysicsRobot::true_joint_positions_rad() const {
  JointArray q{};
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) q[i] = impl_->d->qpos[impl_->qpos[i]];
  return q;
}

JointArray PhysicsRobot::true_joint_velocities_rad_s() const {
  JointArray v{};
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) v[i] = impl_->d->qvel[impl_->dof[i]];
  return v;
}

const ServoParameters& PhysicsRobot::servo_parameters() const { return impl_->servo; }

double PhysicsRobot::hip_yaw_pitch_mismatch_rad() const {
  const Impl& s = *impl_;
  if (s.mimic_qpos < 0) return 0.0;
  return s.d->qpos[s.mimic_qpos] - s.d->qpos[s.qpos[robot::index(robot::Joint::kLHipYawPitch)]];
}

}  // namespace naoloop::physics
