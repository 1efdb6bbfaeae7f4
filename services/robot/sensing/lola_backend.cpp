#include "robot/sensing/lola_backend.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "calibration/offsets/robot_offsets.h"
#include "platform/util/input_error.h"
#include "robot/sensing/wall_clock.h"

namespace naoloop::sensing {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kFrameTimeout = std::chrono::milliseconds(1000);  // LoLA silent this long: it is gone
constexpr double kCommandStreamS = 0.5;  // a command within this long: the motion loop is running
constexpr double kReportEveryS = 10.0;

JointTargets initial_targets(const lola::SensorFrame& first) {
  JointTargets t;
  t.position_rad = first.position_rad;
  t.stiffness = first.stiffness;
  return t;
}

// The LEDs say what the safety path does: chest green following, blue waiting for the first
// command, yellow holding, red crouching or limp; eyes blue while a pose is being reached, green
// when settled there; both ears on while connected.
lola::ActuatorFrame actuator_frame(const JointTargets& out, SafetyState state, bool session, bool moving) {
  lola::ActuatorFrame a;
  a.position_rad = out.position_rad;
  a.stiffness = out.stiffness;
  switch (state) {
    case SafetyState::kFollowing:
      a.chest = {0.0, 1.0, 0.0};
      break;
    case SafetyState::kWaitingForFirst:
      a.chest = {0.0, 0.0, 1.0};
      break;
    case SafetyState::kHolding:
      a.chest = {1.0, 1.0, 0.0};
      break;
    default:
      a.chest = {1.0, 0.0, 0.0};
  }
  if (session) {
    for (int i = 0; i < 8; ++i) {
      const int colour = moving ? 16 : 8;  // blue block or green block of the 24 values
      a.l_eye[static_cast<std::size_t>(colour + i)] = 1.0;
      a.r_eye[static_cast<std::size_t>(colour + i)] = 1.0;
    }
  }
  a.l_ear.fill(1.0);
  a.r_ear.fill(1.0);
  return a;
}

}  // namespace

LolaBackend::Connection LolaBackend::connect(const SensingConfig& config, const util::StopSignal& stop) {
  const std::string& socket_path = config.lola.socket_path;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(config.lola.connect_timeout_s));
  Connection c;
  while (true) {
    try {
      c.stream = lola::connect_lola(socket_path);
      break;
    } catch (const std::exception& e) {
      if (Clock::now() >= deadline || stop.requested()) throw;
      stop.wait_for(std::chrono::milliseconds(100));
    }
  }
  const auto bytes = c.stream->read(std::chrono::milliseconds(5000));
  if (!bytes) throw std::runtime_error("LoLA at " + socket_path + " sent no frame within 5 s");
  c.first = lola::decode_sensor_frame(*bytes);
  return c;
}

SensingConfig LolaBackend::with_robot_id(SensingConfig config, const lola::SensorFrame& first) {
  if (config.robot_id.empty()) {
    config.robot_id = first.robot_config.body_id;
    if (config.robot_id.empty())
      throw util::InputError("--robot", "", "not given, and LoLA's body id is empty");
  }
  return config;
}

LolaBackend::LolaBackend(const dds::DdsOptions& dds_options, const SensingConfig& config,
                         const util::StopSignal& stop)
    : stop_(stop),
      connection_(connect(config, stop)),
      config_(with_robot_id(config, connection_.first)),
      cameras_(config_.cameras == "v4l2"
                   ? std::make_unique<V4l2Cameras>(config_.cameras_config, config_.robot_id)
                   : nullptr),
      safety_(config_.lola.safety, kLolaCycleS, initial_targets(connection_.first)),
      poses_(config_.lola.poses, kLolaCycleS),
      participant_(dds_options, "sensing/" + config_.robot_id, &discovery_),
      robot_id_guard_(participant_, discovery_, config_.robot_id, config_.duplicate_check_s, stop),
      samples_(participant_, config_.robot_id, true),
      image_writer_(participant_, dds::topics::kCameraImage),
      calibration_(participant_, config_.robot_id, robot_offsets_path(config_.config_dir, config_.robot_id),
                   {/*report_unversioned_offsets=*/false, /*remove_unfinished_writes=*/false}),
      calibration_reader_(
          participant_, dds::topics::kCalibrationCommand,
          [this](const msg::CalibrationCommand& m, const auto&) { on_calibration_command(m); }),
      command_reader_(participant_, dds::topics::kJointCommand,
                      [this](const msg::JointCommand& m, const auto&) { on_joint_command(m); }) {}

LolaBackend::~LolaBackend() = default;

void LolaBackend::on_joint_command(const msg::JointCommand& command) {
  if (command.robot_id() != config_.robot_id) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!newest_command_ || command.cycle() >= newest_command_->cycle()) newest_command_ = command;
    last_command_arrival_ = std::chrono::steady_clock::now();
  }
  command_came_.notify_all();
}

void LolaBackend::wait_for_command(std::unique_lock<std::mutex>& lock, std::uint64_t sequence) {
  const double wait_s = config_.lola.command_wait_s;
  const auto now = std::chrono::steady_clock::now();
  const bool commands_come =
      newest_command_ && now - last_command_arrival_ < std::chrono::duration<double>(kCommandStreamS);
  if (!(wait_s > 0.0) || !commands_come || poses_.active()) return;
  const auto answered = [&] { return newest_command_->cycle() >= sequence; };
  if (!command_came_.wait_for(lock, std::chrono::duration<double>(wait_s), answered))
    ++counts_.answered_with_older;
}

void LolaBackend::on_calibration_command(const msg::CalibrationCommand& command) {
  if (command.robot_id() != config_.robot_id) return;
  CalibrationReply reply;
  RobotCalibrationLink::AnsweredCommand answered;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    calibration_.answer_command(command.session_id(), command.command_id());
    answered = calibration_.answered_command();
    reply = execute_calibration_command(command, *this, "returning to the pose it stood in");
    if (reply.executed) reported_settled_ = command.action() == msg::ACTION_CAPTURE;
  }
  calibration_.publish_status(reply.state, reply.message, answered);
}

void LolaBackend::move_to_pose(const std::array<double, robot::kNumJoints>& joint_target_rad,
                               const std::array<double, robot::kNumJoints>& joint_approach_rad) {
  if (!poses_.active()) session_start_ = safety_.output().position_rad;
  poses_.move_to(joint_target_rad, safety_.output().position_rad, joint_approach_rad);
  pending_release_ = false;
}

void LolaBackend::return_from_session() {
  if (!poses_.active()) return;
  poses_.move_to(session_start_, safety_.output().position_rad);
  pending_release_ = true;
}

bool LolaBackend::pose_moving() const { return poses_.moving(); }

void LolaBackend::cycle(const lola::SensorFrame& frame) {
  std::optional<RobotCalibrationLink::AnsweredCommand> settled;  // the command the robot settled for
  lola::ActuatorFrame answer;
  const std::uint64_t sequence = publish(frame);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    wait_for_command(lock, sequence);
    std::optional<JointTargets> command;
    if (poses_.active()) {
      command = poses_.step(frame.position_rad);  // the calibration session drives the joints
      if (!poses_.moving()) {
        if (!reported_settled_) {
          reported_settled_ = true;
          settled = calibration_.answered_command();
        }
        if (pending_release_) {
          poses_.release();
          pending_release_ = false;
        }
      }
    } else if (newest_command_ &&
               (!applied_command_cycle_ || newest_command_->cycle() > *applied_command_cycle_)) {
      JointTargets t;
      t.position_rad = newest_command_->position_rad();
      t.stiffness = newest_command_->stiffness();
      command = t;
      applied_command_cycle_ = newest_command_->cycle();
    }
    const JointTargets& out = safety_.step(command);
    answer = actuator_frame(out, safety_.state(), poses_.active(), poses_.moving());
  }
  connection_.stream->write(lola::encode_actuator_frame(answer));
  ++counts_.cycles;
  if (settled) calibration_.publish_status(msg::STATE_IDLE, "settled", *settled);
  const SafetyState state = safety_.state();
  if (state != reported_state_) {
    std::cerr << "naoloop-sensing: LoLA cycle " << counts_.cycles << ": " << safety_state_name(state) << "\n";
    reported_state_ = state;
  }
}

std::uint64_t LolaBackend::publish(const lola::SensorFrame& frame) {
  const std::uint64_t stamp_ns = wall_clock_ns();
  RobotSample sample;
  sample.position_rad = frame.position_rad;
  sample.stiffness = frame.stiffness;
  sample.current_a = frame.current_a;
  sample.temperature_c = frame.temperature_c;
  sample.torso_roll_rad = frame.angles_rad[0];
  sample.torso_pitch_rad = frame.angles_rad[1];
  sample.gyro_rad_s = frame.gyro_rad_s;
  sample.accel_m_s2 = frame.accel_m_s2;
  sample.fsr_kg = frame.fsr_kg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sample.commanded_rad = safety_.output().position_rad;  // the targets sent
    sample.moving = poses_.active() ? poses_.moving() : safety_.state() == SafetyState::kFollowing;
  }
  const std::uint64_t sequence = sequence_++;
  samples_.publish(stamp_ns, sequence, sample, calibration_.applied());
  return sequence;
}

void LolaBackend::report_counts(const char* when) {
  std::cerr << "naoloop-sensing: LoLA " << when << ": " << counts_.cycles << " cycles, " << counts_.late
            << " late, " << counts_.missed << " missed, " << counts_.malformed << " malformed frames, "
            << counts_.answered_with_older << " answered before their own command came\n";
}

void LolaBackend::write_stats() {
  if (config_.loop_stats_out.empty()) return;
  nlohmann::ordered_json doc = {{"robot_id", config_.robot_id},
                                {"body_id", connection_.first.robot_config.body_id},
                                {"head_id", connection_.first.robot_config.head_id},
                                {"cycle_s", kLolaCycleS},
                                {"cycles", counts_.cycles},
                                {"late_cycles", counts_.late},
                                {"missed_cycles", counts_.missed},
                                {"malformed_frames", counts_.malformed},
                                {"answered_with_older_command", counts_.answered_with_older},
                                {"safety_state_at_end", safety_state_name(safety_.state())},
                                {"speed_limited_cycles", safety_.speed_limited_cycles()},
                                {"clamped_cycles", safety_.clamped_cycles()}};
  offsets::write_atomically(config_.loop_stats_out, doc.dump(2) + "\n");
}

std::uint64_t LolaBackend::run() {
  const auto& rc = connection_.first.robot_config;
  std::cerr << "naoloop-sensing: LoLA at " << config_.lola.socket_path << ", body " << rc.body_id << " ("
            << rc.body_version << "), head " << rc.head_id << " (" << rc.head_version << "); robot id "
            << config_.robot_id << "\n";
  if (cameras_) cameras_->start([this](msg::CameraImage& image) { image_writer_.write(image); });
  try {
    answer_until_stopped();
  } catch (...) {
    if (cameras_) cameras_->stop();
    report_counts("at exit");
    write_stats();
    throw;
  }
  if (cameras_) cameras_->stop();
  report_counts("at exit");
  write_stats();
  std::cerr << "naoloop-sensing: stopped after " << counts_.cycles << " LoLA cycles\n";
  return counts_.cycles;
}

void LolaBackend::answer_queued_frames() {
  lola::SensorFrame newest = connection_.first;
  std::uint64_t skipped = 0;
  while (const auto queued = connection_.stream->read(std::chrono::milliseconds(0))) {
    newest = lola::decode_sensor_frame(*queued);
    ++skipped;
  }
  if (skipped > 0)
    std::cerr << "naoloop-sensing: skipped " << skipped << " LoLA frames that queued during start-up\n";
  cycle(newest);
}

std::uint64_t LolaBackend::answer_until_stopped() {
  const std::uint64_t max_cycles =
      config_.duration_s > 0.0 ? static_cast<std::uint64_t>(std::llround(config_.duration_s / kLolaCycleS))
                               : 0;
  answer_queued_frames();
  auto last_arrival = Clock::now();
  auto last_report = last_arrival;
  LolaCycleCounts reported = counts_;
  while (true) {
    const bool stop = stop_.requested() || (max_cycles > 0 && counts_.cycles >= max_cycles);
    if (stop && !safety_.shutting_down()) {
      std::lock_guard<std::mutex> lock(mutex_);
      safety_.begin_shutdown();
      std::cerr << "naoloop-sensing: stopping: lowering to the crouch, then stiffness 0\n";
    }
    if (safety_.shutdown_done()) break;  // the last answer sent had stiffness 0
    if (const std::string other = robot_id_guard_.conflict(); !other.empty()) throw std::runtime_error(other);
    if (cameras_ && !cameras_->failure().empty()) throw std::runtime_error(cameras_->failure());
    const auto bytes = connection_.stream->read(kFrameTimeout);
    if (!bytes)
      throw std::runtime_error("LoLA sent no frame for 1 s (after " + std::to_string(counts_.cycles) +
                               " cycles)");
    const auto arrival = Clock::now();
    const double gap_cycles = std::chrono::duration<double>(arrival - last_arrival).count() / kLolaCycleS;
    last_arrival = arrival;
    if (gap_cycles > 1.5) {
      ++counts_.late;
      counts_.missed += static_cast<std::uint64_t>(std::max(0.0, std::round(gap_cycles) - 1.0));
    }
    lola::SensorFrame frame;
    try {
      frame = lola::decode_sensor_frame(*bytes);
    } catch (const lola::FrameError& e) {
      if (counts_.malformed++ < 5)
        std::cerr << "naoloop-sensing: " << e.what() << "; holding the last answer\n";
      std::lock_guard<std::mutex> lock(mutex_);
      connection_.stream->write(lola::encode_actuator_frame(
          actuator_frame(safety_.output(), safety_.state(), poses_.active(), poses_.moving())));
      continue;
    }
    cycle(frame);
    if (std::chrono::duration<double>(arrival - last_report).count() >= kReportEveryS) {
      if (counts_.late != reported.late || counts_.malformed != reported.malformed) report_counts("so far");
      reported = counts_;
      last_report = arrival;
    }
  }
  return counts_.cycles;
}

}  // namespace naoloop::sensing
