#include "robot/sensing/physics_backend.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

#include "calibration/core/parameters.h"
#include "calibration/offsets/robot_offsets.h"
#include "calibration/rig/template_robot.h"
#include "localization/field/field_dimensions.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"
#include "robot/sensing/field_camera.h"
#include "robot/sensing/wall_clock.h"

namespace naoloop::sensing {
namespace {

constexpr double kPhysicsStepS = 0.002;
constexpr double kFirstFrameWaitS = 30.0;   // lockstep: discovery of the stability service
constexpr double kFirstFrameRepeatS = 0.2;  // lockstep: the first frame again until answered
constexpr double kCommandWaitS = 1.0;       // lockstep: a frame's answer, while commands arrive

physics::PhysicsConfig physics_config(const SensingConfig& config) {
  physics::PhysicsConfig p;
  p.cycle_s = physics_cycle_s(physics_rate_hz(config));
  p.timestep_s = kPhysicsStepS;
  p.floor_pitch_deg = config.physics.floor_pitch_deg;
  p.seed = config.seed;
  return p;
}

// The pose the robot is put down in: standing, stiffness 1.
JointTargets standing_initial() {
  JointTargets initial;
  initial.position_rad = robot::standing_pose_rad();
  initial.stiffness.fill(1.0);
  return initial;
}

std::int64_t to_ns(const timespec& t) {
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

timespec from_ns(std::int64_t ns) {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  t.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return t;
}

}  // namespace

double physics_rate_hz(const SensingConfig& config) { return config.rate_hz.value_or(kPhysicsRateHz); }

double physics_cycle_s(double rate_hz) {
  if (!(rate_hz > 0.0)) throw util::InputError("--rate-hz", "", "must be positive");
  const double steps = std::round(1.0 / rate_hz / kPhysicsStepS);
  const double cycle_s = steps * kPhysicsStepS;
  if (steps < 1 || std::abs(cycle_s * rate_hz - 1.0) > 0.005) {
    throw util::InputError("--rate-hz", "",
                           "the physics backend needs a cycle of whole 2 ms steps (83.3 Hz = 12 ms, 100 Hz = "
                           "10 ms), got " +
                               std::to_string(rate_hz) + " Hz");
  }
  return cycle_s;
}

PhysicsBackend::PhysicsBackend(const dds::DdsOptions& dds_options, const SensingConfig& config,
                               const util::StopSignal& stop)
    : config_(config),
      physics_(config.physics),
      stop_(stop),
      robot_(physics_config(config)),
      cycle_s_(robot_.config().cycle_s),
      safety_(physics_.safety, cycle_s_, standing_initial()),
      truth_(robot_.total_mass_kg(), config.seed, cycle_s_, physics_.floor_pitch_deg,
             physics_.truth_decimation),
      participant_(dds_options, "sensing/" + config.robot_id, &discovery_),
      pushes_(participant_, config.robot_id,
              physics_.clock == LoopClock::kLockstep ? PushTiming::kLockstep : PushTiming::kRealtime),
      robot_id_guard_(participant_, discovery_, config.robot_id, config.duplicate_check_s, stop),
      samples_(participant_, config.robot_id, true),
      command_reader_(participant_, dds::topics::kJointCommand,
                      [this](const msg::JointCommand& m, const auto&) { on_command(m); }),
      nao_(kinematics::NaoModel::load_default()),
      field_(field::load_field_dimensions(field::default_field_path())) {
  if (config_.robot_id.empty()) throw util::InputError("--robot", "", "is empty");
  if (config_.duration_s > 0.0)
    max_cycles_ = static_cast<std::uint64_t>(std::llround(config_.duration_s / cycle_s_));
  initial_ = standing_initial();
  applied_ = initial_;
  robot_.reset(initial_.position_rad);
  snapshot_camera_pose();
  if (physics_.field_image_rate_hz > 0.0) start_field_images();
}

PhysicsBackend::~PhysicsBackend() = default;

void PhysicsBackend::start_field_images() {
  // The same robot as the template rig's of this seed: its hidden camera offsets.
  const calibration::ParamVector hidden = rig::draw_hidden_parameters(config_.seed);
  for (const kinematics::CameraId id : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
    const double* xyz = calibration::camera_correction(hidden.data(), id);
    std::copy(xyz, xyz + 3, hidden_camera_xyz_rad_[id == kinematics::CameraId::kTop ? 0 : 1].begin());
  }
  const SensingConfig& c = config_;
  const ImageEncoding encoding = image_encoding_from_name(c.sim.image_encoding);
  image_writer_ = std::make_unique<dds::CameraImageWriter>(participant_, dds::topics::kCameraImage);
  field_images_ = std::make_unique<SimCameraStream>(
      *image_writer_,
      SimCameraStreamConfig{c.robot_id, c.seed, physics_.field_image_rate_hz, c.sim.image_width_px,
                            c.sim.image_height_px, c.sim.image_encoding, "naoloop-sensing"},
      [this](kinematics::CameraId camera) { return field_from_optical(camera); },
      std::make_unique<FieldCamera>(field_, "top", c.sim.image_width_px, c.sim.image_height_px, encoding,
                                    field_render::FieldScene{}),
      std::make_unique<FieldCamera>(field_, "bottom", c.sim.image_width_px, c.sim.image_height_px, encoding,
                                    field_render::FieldScene{}));
}

void PhysicsBackend::snapshot_camera_pose() {
  const physics::GroundTruth gt = robot_.ground_truth();
  const physics::JointArray joints = robot_.true_joint_positions_rad();
  std::lock_guard<std::mutex> lock(camera_mutex_);
  torso_in_world_ = gt.torso_in_world;
  head_rad_ = {joints[*robot::joint_index("HeadYaw")], joints[*robot::joint_index("HeadPitch")]};
}

kinematics::Transformd PhysicsBackend::field_from_optical(kinematics::CameraId camera) {
  Eigen::Isometry3d torso;
  std::array<double, 2> head;
  {
    std::lock_guard<std::mutex> lock(camera_mutex_);
    torso = torso_in_world_;
    head = head_rad_;
  }
  const auto& start = physics_.field_start;
  kinematics::Transformd field_from_world =
      kinematics::Transformd::FromRotation(kinematics::rotation_z(start[2]));
  field_from_world.translation = Eigen::Vector3d(start[0], start[1], 0.0);
  kinematics::Transformd world_from_torso;
  world_from_torso.rotation = torso.rotation();
  world_from_torso.translation = torso.translation();
  const auto& correction = hidden_camera_xyz_rad_[camera == kinematics::CameraId::kTop ? 0 : 1];
  return field_from_world * world_from_torso * nao_.optical_in_torso(camera, head.data(), correction.data());
}

void PhysicsBackend::on_command(const msg::JointCommand& command) {
  if (command.robot_id() != config_.robot_id) return;
  const std::uint64_t received_ns = wall_clock_ns();
  std::lock_guard<std::mutex> lock(command_mutex_);
  // The first frame's answer waits for discovery (lockstep publishes it until answered): not counted.
  if (command.cycle() > 0 && (!newest_latency_cycle_ || command.cycle() > *newest_latency_cycle_)) {
    newest_latency_cycle_ = command.cycle();
    const double latency_ms =
        (static_cast<double>(received_ns) - static_cast<double>(command.sensor_stamp_ns())) * 1e-6;
    stats_.add_latency_ms(latency_ms);
  }
  if (!newest_ || command.cycle() >= newest_->command.cycle()) {
    newest_ = ReceivedCommand{command, received_ns};
    command_arrived_.notify_all();
  }
}

std::optional<PhysicsBackend::ReceivedCommand> PhysicsBackend::newest_command(std::uint64_t min_cycle) {
  std::lock_guard<std::mutex> lock(command_mutex_);
  if (newest_ && newest_->command.cycle() >= min_cycle) return newest_;
  return std::nullopt;
}

std::optional<PhysicsBackend::ReceivedCommand> PhysicsBackend::wait_for_command(std::uint64_t cycle,
                                                                                double timeout_s,
                                                                                bool republish) {
  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  std::unique_lock<std::mutex> lock(command_mutex_);
  while (!(newest_ && newest_->command.cycle() >= cycle)) {
    if (stop_.requested() || Clock::now() >= deadline) return std::nullopt;
    auto until = deadline;
    if (republish)
      until = std::min(deadline,
                       Clock::now() + std::chrono::milliseconds(static_cast<int>(kFirstFrameRepeatS * 1000)));
    command_arrived_.wait_until(lock, until);
    if (republish && !(newest_ && newest_->command.cycle() >= cycle)) {
      lock.unlock();
      publish(cycle);
      lock.lock();
    }
  }
  return newest_;
}

void PhysicsBackend::apply(const std::optional<ReceivedCommand>& received) {
  std::optional<JointTargets> command;
  if (received && (!last_applied_cycle_ || received->command.cycle() > *last_applied_cycle_)) {
    JointTargets targets;
    targets.position_rad = received->command.position_rad();
    targets.stiffness = received->command.stiffness();
    command = targets;
    last_applied_cycle_ = received->command.cycle();
  }
  applied_ = safety_.step(command);
  physics::JointCommandFrame frame;
  frame.position_rad = applied_.position_rad;
  frame.stiffness = applied_.stiffness;
  robot_.set_command(frame);
  const SafetyState state = safety_.state();
  if (state != reported_state_) {
    const auto& p = safety_.parameters();
    std::cerr << "naoloop-sensing: cycle " << cycle_ << ": " << safety_state_name(state);
    if (state == SafetyState::kHolding) std::cerr << " (no joint command; holding for " << p.hold_s << " s)";
    if (state == SafetyState::kCrouching) std::cerr << " over " << p.crouch_s << " s";
    if (state == SafetyState::kRamping) std::cerr << " to 0 over " << p.ramp_s << " s";
    if (state == SafetyState::kFollowing && reported_state_ != SafetyState::kWaitingForFirst)
      std::cerr << " again";
    std::cerr << "\n";
    reported_state_ = state;
  }
}

void PhysicsBackend::record_truth() {
  const physics::GroundTruth gt = robot_.ground_truth();
  TruthSample sample;
  sample.time_s = static_cast<double>(cycle_) * cycle_s_;
  sample.cycle = cycle_;
  sample.torso_in_world = gt.torso_in_world;
  sample.left_sole_height_m = gt.left_sole_height_m;
  sample.right_sole_height_m = gt.right_sole_height_m;
  sample.fallen = gt.fallen;
  const bool fell_before = truth_.fell();
  truth_.add(sample);
  if (!fell_before && truth_.fell()) {
    std::cerr << "naoloop-sensing: the robot fell at " << sample.time_s << " s (cycle " << cycle_ << ")\n";
  }
}

void PhysicsBackend::publish(std::uint64_t sequence_number) {
  const physics::SensorFrame s = robot_.sensors();
  RobotSample sample;
  sample.position_rad = s.position_rad;
  sample.commanded_rad = applied_.position_rad;
  sample.stiffness = s.stiffness;
  sample.current_a = s.current_a;
  sample.temperature_c = s.temperature_c;
  sample.moving = safety_.state() == SafetyState::kFollowing;
  sample.torso_roll_rad = s.torso_roll_rad;
  sample.torso_pitch_rad = s.torso_pitch_rad;
  sample.gyro_rad_s = s.gyro_rad_s;
  sample.accel_m_s2 = s.accel_m_s2;
  sample.fsr_kg = s.fsr_kg;
  samples_.publish(wall_clock_ns(), sequence_number, sample, std::nullopt);  // no offsets: version 0
}

std::uint64_t PhysicsBackend::run() {
  std::cerr << "naoloop-sensing: robot " << config_.robot_id << " (physics) publishing at "
            << physics_rate_hz(config_) << " Hz\n";
  std::cerr << "naoloop-sensing: physics NAO, " << robot_.total_mass_kg() << " kg, cycle " << cycle_s_ * 1000
            << " ms, " << (physics_.clock == LoopClock::kLockstep ? "lockstep" : "real time") << ", seed "
            << config_.seed << "\n";
  try {
    run_loop();
  } catch (...) {
    write_outputs();
    throw;
  }
  write_outputs();
  std::cerr << "naoloop-sensing: stopped after " << cycle_ << " cycles\n";
  return cycle_;
}

void PhysicsBackend::run_loop() {
  if (physics_.clock == LoopClock::kLockstep) {
    run_lockstep();
  } else {
    run_realtime();
  }
}

void PhysicsBackend::run_realtime() {
  const std::int64_t period_ns = std::llround(cycle_s_ * 1e9);
  record_truth();
  publish(cycle_);
  timespec now_ts;
  clock_gettime(CLOCK_MONOTONIC, &now_ts);
  std::int64_t deadline_ns = to_ns(now_ts);  // after the first frame: its one-off set-up is not jitter
  while (!stop_.requested() && (max_cycles_ == 0 || cycle_ < max_cycles_)) {
    if (const std::string other = robot_id_guard_.conflict(); !other.empty()) throw std::runtime_error(other);
    deadline_ns += period_ns;
    const timespec deadline = from_ns(deadline_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
    }
    clock_gettime(CLOCK_MONOTONIC, &now_ts);
    const std::int64_t late_ns = to_ns(now_ts) - deadline_ns;
    stats_.add_jitter_ms(static_cast<double>(late_ns) * 1e-6);
    if (late_ns > period_ns) stats_.count_overrun();
    if (late_ns > 10 * period_ns) deadline_ns = to_ns(now_ts);  // overloaded: no burst to catch up
    // The frame published last cycle (cycle_) should have its answer by now.
    const auto received = newest_command(0);
    if (!received || received->command.cycle() < cycle_) {
      count_unanswered_frame();
    }
    step_cycle(received);
  }
}

void PhysicsBackend::count_unanswered_frame() {
  if (safety_.state() == SafetyState::kWaitingForFirst) {
    stats_.count_before_first_command();
  } else {
    stats_.count_missed();
  }
}

void PhysicsBackend::step_cycle(const std::optional<ReceivedCommand>& received) {
  apply(received);
  pushes_.apply_due(cycle_, [this](const msg::PushCommand& p) {
    robot_.push(p.body(), Eigen::Vector3d(p.force_n()[0], p.force_n()[1], p.force_n()[2]), p.duration_s());
  });
  robot_.step_cycle();
  if (field_images_) snapshot_camera_pose();
  ++cycle_;
  stats_.count_cycle();
  record_truth();
  publish(cycle_);
}

void PhysicsBackend::run_lockstep() {
  record_truth();
  publish(cycle_);
  auto received = wait_for_command(cycle_, kFirstFrameWaitS, true);
  while (!stop_.requested() && (max_cycles_ == 0 || cycle_ < max_cycles_)) {
    if (const std::string other = robot_id_guard_.conflict(); !other.empty()) throw std::runtime_error(other);
    if (!received || received->command.cycle() != cycle_) {
      received.reset();  // only the answer to this frame counts
      count_unanswered_frame();
    }
    step_cycle(received);
    const double bound = safety_.state() == SafetyState::kFollowing ? kCommandWaitS : cycle_s_;
    received = wait_for_command(cycle_, bound, false);
  }
}

void PhysicsBackend::write_outputs() {
  if (!config_.truth_out.empty()) truth_.write(config_.truth_out);
  if (!config_.loop_stats_out.empty()) {
    nlohmann::ordered_json doc;
    {
      std::lock_guard<std::mutex> lock(command_mutex_);
      doc = stats_.to_json();
    }
    doc["clock"] = physics_.clock == LoopClock::kLockstep ? "lockstep" : "realtime";
    doc["rate_hz"] = 1.0 / cycle_s_;
    doc["cycle_s"] = cycle_s_;
    doc["watchdog"] = {{"hold_s", safety_.parameters().hold_s},
                       {"crouch_s", safety_.parameters().crouch_s},
                       {"ramp_s", safety_.parameters().ramp_s},
                       {"state_at_end", safety_state_name(safety_.state())},
                       {"speed_limited_cycles", safety_.speed_limited_cycles()},
                       {"clamped_cycles", safety_.clamped_cycles()}};
    offsets::write_atomically(config_.loop_stats_out, doc.dump(2) + "\n");
  }
}

}  // namespace naoloop::sensing
