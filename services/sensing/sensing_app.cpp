#include "sensing/sensing_app.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "dds/offsets_codec.h"
#include "util/shutdown_signal.h"

namespace naoloop::sensing {
namespace {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

std::string offsets_path(const SensingConfig& config) {
  std::string dir = config.config_dir;
  if (dir.empty()) {
    const char* home = std::getenv("HOME");
    dir = std::string(home != nullptr ? home : ".") + "/.naoloop/robot/" + config.robot_id;
  }
  return dir + "/offsets.yaml";
}

SensingApp::SensingApp(const dds::DdsOptions& dds_options, const SensingConfig& config)
    : config_(config),
      robot_(config.seed),
      participant_(dds_options, "sensing/" + config.robot_id),
      joint_writer_(participant_, dds::topics::kJointState),
      inertial_writer_(participant_, dds::topics::kInertialState),
      offsets_reader_(participant_, dds::topics::kCalibrationOffsets,
                      [this](const msg::CalibrationOffsets& m, const auto&) { on_offsets(m); }) {
  if (config_.robot_id.empty()) throw std::invalid_argument("robot id is empty");
  const std::string path = offsets_path(config_);
  if (std::filesystem::exists(path)) {
    try {
      auto stored = offsets::load_offsets(path);
      if (stored.robot_id != config_.robot_id) {
        throw std::invalid_argument("it belongs to robot '" + stored.robot_id + "'");
      }
      std::lock_guard<std::mutex> lock(offsets_mutex_);
      if (!offsets_ || offsets_->version < stored.version) offsets_ = std::move(stored);
      std::cerr << "naoloop-sensing: applying stored offsets version " << offsets_->version << " from " << path << "\n";
    } catch (const std::exception& e) {
      // Left in place untouched; a newer valid version from the station replaces it.
      std::cerr << "naoloop-sensing: ignoring stored offsets " << path << ": " << e.what() << "\n";
    }
  }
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

void SensingApp::on_offsets(const msg::CalibrationOffsets& message) {
  if (message.robot_id() != config_.robot_id) return;
  offsets::RobotOffsets received;
  try {
    received = dds::from_message(message);
  } catch (const std::exception& e) {
    std::cerr << "naoloop-sensing: rejecting offsets version " << message.version() << ": " << e.what() << "\n";
    return;
  }
  std::lock_guard<std::mutex> lock(offsets_mutex_);
  if (offsets_ && offsets_->version >= received.version) return;
  try {
    offsets::save_offsets(offsets_path(config_), received);  // stored before it is applied
  } catch (const std::exception& e) {
    std::cerr << "naoloop-sensing: cannot store offsets version " << received.version << ": " << e.what() << "\n";
    return;
  }
  std::cerr << "naoloop-sensing: applying offsets version " << received.version << " from station '"
            << received.station_id << "'\n";
  offsets_ = std::move(received);
}

void SensingApp::publish_cycle(std::uint64_t sequence_number) {
  const std::uint64_t stamp_ns = now_ns();
  const sim::JointReading joints = robot_.read_joints();
  std::array<double, robot::kNumJoints> calibrated = joints.position_rad;
  std::array<double, 2> inertial_offset{};
  std::uint32_t version = 0;
  {
    std::lock_guard<std::mutex> lock(offsets_mutex_);
    if (offsets_) {
      for (std::size_t i = 0; i < calibrated.size(); ++i) calibrated[i] += offsets_->joint_offset_rad[i];
      inertial_offset = offsets_->inertial_offset_rad;
      version = offsets_->version;
    }
  }
  msg::JointState joint_state;
  joint_state.robot_id(config_.robot_id);
  joint_state.stamp_ns(stamp_ns);
  joint_state.sequence_number(sequence_number);
  joint_state.position_rad(calibrated);
  joint_state.raw_position_rad(joints.position_rad);
  joint_state.commanded_rad(joints.commanded_rad);
  joint_state.current_a(joints.current_a);
  joint_state.temperature_c(joints.temperature_c);
  joint_state.offsets_version(version);
  joint_state.moving(joints.moving);
  joint_writer_.write(joint_state);

  const sim::InertialReading imu = robot_.read_inertial();
  msg::InertialState inertial;
  inertial.robot_id(config_.robot_id);
  inertial.stamp_ns(stamp_ns);
  inertial.sequence_number(sequence_number);
  inertial.torso_roll_rad(imu.torso_roll_rad + inertial_offset[0]);
  inertial.torso_pitch_rad(imu.torso_pitch_rad + inertial_offset[1]);
  inertial.raw_torso_roll_rad(imu.torso_roll_rad);
  inertial.raw_torso_pitch_rad(imu.torso_pitch_rad);
  inertial.offsets_version(version);
  inertial.gyro_rad_s(imu.gyro_rad_s);
  inertial.accel_m_s2(imu.accel_m_s2);
  inertial_writer_.write(inertial);
}

}  // namespace naoloop::sensing
