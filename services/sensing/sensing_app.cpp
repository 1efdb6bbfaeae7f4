#include "sensing/sensing_app.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "util/shutdown_signal.h"

namespace naoloop::sensing {
namespace {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

SensingApp::SensingApp(const dds::DdsOptions& dds_options, const SensingConfig& config)
    : config_(config),
      robot_(config.seed),
      participant_(dds_options, "sensing/" + config.robot_id),
      joint_writer_(participant_, dds::topics::kJointState),
      inertial_writer_(participant_, dds::topics::kInertialState) {
  if (config_.robot_id.empty()) throw std::invalid_argument("robot id is empty");
  if (!(config_.rate_hz > 0.0 && config_.rate_hz <= 1000.0)) {
    throw std::invalid_argument("rate " + std::to_string(config_.rate_hz) + " Hz is outside (0, 1000]");
  }
}

std::uint64_t SensingApp::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.rate_hz));
  const auto start = Clock::now();
  auto next = start;
  std::uint64_t cycles = 0;
  while (!util::shutdown_requested()) {
    if (config_.duration_s > 0.0 && Clock::now() - start >= std::chrono::duration<double>(config_.duration_s)) break;
    robot_.step(1.0 / config_.rate_hz);
    publish_cycle(cycles++);
    next += period;
    std::this_thread::sleep_until(next);
    if (Clock::now() - next > 10 * period) next = Clock::now();  // overloaded: do not burst to catch up
  }
  return cycles;
}

void SensingApp::publish_cycle(std::uint64_t sequence_number) {
  const std::uint64_t stamp_ns = now_ns();
  const sim::JointReading joints = robot_.read_joints();
  msg::JointState joint_state;
  joint_state.robot_id(config_.robot_id);
  joint_state.stamp_ns(stamp_ns);
  joint_state.sequence_number(sequence_number);
  joint_state.position_rad(joints.position_rad);
  joint_state.commanded_rad(joints.commanded_rad);
  joint_state.current_a(joints.current_a);
  joint_state.temperature_c(joints.temperature_c);
  joint_state.offsets_version(0);
  joint_state.moving(joints.moving);
  joint_writer_.write(joint_state);

  const sim::InertialReading imu = robot_.read_inertial();
  msg::InertialState inertial;
  inertial.robot_id(config_.robot_id);
  inertial.stamp_ns(stamp_ns);
  inertial.sequence_number(sequence_number);
  inertial.torso_roll_rad(imu.torso_roll_rad);
  inertial.torso_pitch_rad(imu.torso_pitch_rad);
  inertial.gyro_rad_s(imu.gyro_rad_s);
  inertial.accel_m_s2(imu.accel_m_s2);
  inertial_writer_.write(inertial);
}

}  // namespace naoloop::sensing
