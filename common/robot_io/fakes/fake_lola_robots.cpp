#include "robot_io/fakes/fake_lola_robots.h"

#include <cmath>
#include <fstream>
#include <iterator>

#include "platform/util/input_error.h"
#include "robot_io/lola/codec.h"
#include "robot_io/lola/frame_stream.h"
#ifdef NAOLOOP_HAVE_PHYSICS
#include "motion/physics/physics_robot.h"
#endif

namespace naoloop::fakes {
namespace {

constexpr double kCycleS = 0.012;

lola::SensorFrame base_frame(const lola::RobotConfig& config) {
  lola::SensorFrame f;
  f.robot_config = config;
  f.accel_m_s2 = {0.0, 0.0, 9.81};
  f.battery = {1.0, 0.0, -1.2, 30.0};
  f.temperature_c.fill(35.0);
  f.sonar_m = {2.55, 2.55};
  return f;
}

class StandingRobot final : public FakeLolaRobot {
 public:
  explicit StandingRobot(const std::string& body_id) : frame_(base_frame(fake_robot_config(body_id))) {
    frame_.position_rad = robot::standing_pose_rad();
    frame_.fsr_kg.fill(1.3);
  }
  lola::SensorFrame sense() override { return frame_; }
  void actuate(const lola::ActuatorFrame& a) override {
    frame_.position_rad = a.position_rad;  // ideal servos
    frame_.stiffness = a.stiffness;
  }
  void step() override {}

 private:
  lola::SensorFrame frame_;
};

class ReplayRobot final : public FakeLolaRobot {
 public:
  explicit ReplayRobot(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw util::InputError(file, "", "cannot be read");
    const lola::Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      for (const auto& frame : lola::split_frames(bytes)) {
        try {
          frames_.push_back(lola::decode_sensor_frame(frame));
        } catch (const lola::FrameError& e) {
          throw util::InputError(file, e.key(), "frame " + std::to_string(frames_.size()) + ": " + e.what());
        }
      }
    } catch (const lola::FrameError& e) {
      throw util::InputError(file, "", e.what());
    }
    if (frames_.empty()) throw util::InputError(file, "", "holds no frame");
  }
  lola::SensorFrame sense() override { return frames_[next_ % frames_.size()]; }
  void actuate(const lola::ActuatorFrame&) override {}
  void step() override { ++next_; }

 private:
  std::vector<lola::SensorFrame> frames_;
  std::size_t next_ = 0;
};

#ifdef NAOLOOP_HAVE_PHYSICS
class PhysicsLolaRobot final : public FakeLolaRobot {
 public:
  PhysicsLolaRobot(const std::string& body_id, std::uint64_t seed)
      : config_(fake_robot_config(body_id)), robot_(make_config(seed)) {
    robot_.reset(robot::standing_pose_rad());
    physics::JointCommandFrame hold;
    hold.position_rad = robot::standing_pose_rad();
    hold.stiffness.fill(1.0);
    robot_.set_command(hold);  // put down standing and stiff, as the physics backend does
  }
  lola::SensorFrame sense() override { return physics_sensor_frame(robot_.sensors(), config_); }
  void actuate(const lola::ActuatorFrame& a) override { robot_.set_command(physics_command(a)); }
  void step() override { robot_.step_cycle(); }

 private:
  static physics::PhysicsConfig make_config(std::uint64_t seed) {
    physics::PhysicsConfig p;
    p.cycle_s = kCycleS;
    p.timestep_s = 0.002;
    p.seed = seed;
    return p;
  }
  lola::RobotConfig config_;
  physics::PhysicsRobot robot_;
};
#endif

rig::TemplateRobotOptions sim_options(double backlash_deg) {
  rig::TemplateRobotOptions options;
  options.backlash_rad = backlash_deg * M_PI / 180.0;
  return options;
}

}  // namespace

lola::RobotConfig fake_robot_config(const std::string& body_id) {
  return {body_id, "6.0.0", "P0000000000000000001", "6.0.0"};
}

std::unique_ptr<FakeLolaRobot> make_standing_robot(const std::string& body_id) {
  return std::make_unique<StandingRobot>(body_id);
}

std::unique_ptr<FakeLolaRobot> make_replay_robot(const std::string& file) {
  return std::make_unique<ReplayRobot>(file);
}

#ifdef NAOLOOP_HAVE_PHYSICS
std::unique_ptr<FakeLolaRobot> make_physics_robot(const std::string& body_id, std::uint64_t seed) {
  return std::make_unique<PhysicsLolaRobot>(body_id, seed);
}

lola::SensorFrame physics_sensor_frame(const physics::SensorFrame& s, const lola::RobotConfig& config) {
  lola::SensorFrame f = base_frame(config);
  f.position_rad = s.position_rad;
  f.stiffness = s.stiffness;
  f.current_a = s.current_a;
  f.temperature_c = s.temperature_c;
  f.gyro_rad_s = s.gyro_rad_s;
  f.accel_m_s2 = s.accel_m_s2;
  f.angles_rad = {s.torso_roll_rad, s.torso_pitch_rad};
  f.fsr_kg = s.fsr_kg;
  return f;
}

physics::JointCommandFrame physics_command(const lola::ActuatorFrame& a) {
  physics::JointCommandFrame frame;
  frame.position_rad = a.position_rad;
  frame.stiffness = a.stiffness;
  return frame;
}
#endif

SimLolaRobot::SimLolaRobot(const std::string& body_id, std::uint64_t seed, double backlash_deg,
                           const std::string& hidden_file)
    : config_(fake_robot_config(body_id)),
      setup_(calibration::CalibrationSetup::load_default()),
      robot_(hidden_file.empty()
                 ? rig::TemplateRobot(setup_.model, feet_, seed, sim_options(backlash_deg))
                 : rig::TemplateRobot(setup_.model, feet_, rig::load_hidden_parameters(hidden_file), seed,
                                      sim_options(backlash_deg))) {
  stiffness_.fill(1.0);  // the template's servos hold the stance
}

lola::SensorFrame SimLolaRobot::sense() {
  std::lock_guard<std::mutex> lock(mutex_);
  const rig::JointReading joints = robot_.read_joints();
  const rig::InertialReading imu = robot_.read_inertial();
  lola::SensorFrame f = base_frame(config_);
  f.position_rad = joints.position_rad;
  f.stiffness = stiffness_;
  for (std::size_t i = 0; i < lola::kNumJoints; ++i) {
    f.current_a[i] = joints.current_a[i];
    f.temperature_c[i] = joints.temperature_c[i];
  }
  f.angles_rad = {imu.torso_roll_rad, imu.torso_pitch_rad};
  f.gyro_rad_s = imu.gyro_rad_s;
  f.accel_m_s2 = imu.accel_m_s2;
  f.fsr_kg.fill(5.2 / 8.0);  // both feet fixed in the template
  return f;
}

void SimLolaRobot::actuate(const lola::ActuatorFrame& a) {
  std::lock_guard<std::mutex> lock(mutex_);
  stiffness_ = a.stiffness;
  if (!commanded_ || a.position_rad != last_target_) {
    robot_.command(a.position_rad);  // the template robot's servos follow at its joint speeds
    last_target_ = a.position_rad;
    commanded_ = true;
  }
}

void SimLolaRobot::step() {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_.step(kCycleS);
}

kinematics::Transformd SimLolaRobot::camera_pose(kinematics::CameraId camera) {
  std::lock_guard<std::mutex> lock(mutex_);
  return robot_.optical_in_feet(camera);
}

}  // namespace naoloop::fakes
