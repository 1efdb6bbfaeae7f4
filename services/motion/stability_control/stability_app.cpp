#include "motion/stability_control/stability_app.h"

#include <chrono>
#include <iostream>
#include <stdexcept>

#include "motion/walk_engines/engine_factory.h"
#include "platform/dds/json_codec.h"
#include "platform/util/clock.h"
#include "platform/util/input_error.h"

namespace naoloop::stability_control {
namespace {

// After skipped frames the engine catches up in one step of several cycles, at most this many.
constexpr std::uint64_t kMaxCyclesPerStep = 3;

using util::now_ns;

stability::MotionMode to_engine(msg::MotionMode mode) {
  switch (mode) {
    case msg::MOTION_WALK:
      return stability::MotionMode::kWalk;
    case msg::MOTION_KICK:
      return stability::MotionMode::kKick;
    case msg::MOTION_STAND:
      break;
  }
  return stability::MotionMode::kStand;
}

msg::MotionMode to_wire(stability::MotionMode mode) {
  switch (mode) {
    case stability::MotionMode::kWalk:
      return msg::MOTION_WALK;
    case stability::MotionMode::kKick:
      return msg::MOTION_KICK;
    case stability::MotionMode::kStand:
      break;
  }
  return msg::MOTION_STAND;
}

msg::SupportFoot to_wire(stability::SupportFoot foot) {
  switch (foot) {
    case stability::SupportFoot::kLeft:
      return msg::SUPPORT_LEFT;
    case stability::SupportFoot::kRight:
      return msg::SUPPORT_RIGHT;
    case stability::SupportFoot::kBoth:
      break;
  }
  return msg::SUPPORT_BOTH;
}

walk::WalkRequest to_engine(const msg::WalkRequest& m) {
  walk::WalkRequest r;
  r.mode = to_engine(m.mode());
  r.forward_mps = m.forward_mps();
  r.left_mps = m.left_mps();
  r.turn_rad_s = m.turn_rad_s();
  r.kick_foot = m.kick_foot() == msg::KICK_RIGHT ? walk::WalkRequest::KickFoot::kRight
                                                 : walk::WalkRequest::KickFoot::kLeft;
  return r;
}

double checked_rate(double rate_hz) {
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) {
    throw util::InputError("--rate-hz", "", "must be in (0, 1000], got " + std::to_string(rate_hz));
  }
  return rate_hz;
}

// The odometry's turns from the gyro, its steps scaled as the engine's configuration says.
walk::GyroOdometryParameters gyro_odometry_parameters(const walk::WalkingEngine& engine) {
  walk::GyroOdometryParameters p;
  p.step_scale = engine.odometry_scale();
  return p;
}

}  // namespace

StabilityApp::StabilityApp(const dds::DdsOptions& dds_options, const StabilityConfig& config)
    : config_(config),
      dt_s_(1.0 / checked_rate(config.rate_hz)),
      model_(kinematics::NaoModel::load_default()),
      engine_parameters_(walk_engines::load_engine_parameters({config.walk_config, config.preview_config})),
      engine_(walk_engines::make_walking_engine(config.engine, model_, engine_parameters_)),
      controller_(stability::make_balance_controller(config.controller, config.balance_config)),
      participant_(dds_options, "stability/" + config.robot_id),
      command_writer_(participant_, dds::topics::kJointCommand),
      state_writer_(participant_, dds::topics::kStabilityState),
      odometry_writer_(participant_, dds::topics::kOdometry),
      gyro_odometry_(gyro_odometry_parameters(*engine_)),
      joint_reader_(participant_, dds::topics::kJointState,
                    [this](const msg::JointState& m, const auto&) {
                      if (m.robot_id() != config_.robot_id) return;
                      std::lock_guard<std::mutex> lock(mutex_);
                      assembler_.add(m, now_ns());
                      ++arrivals_;
                      wake_.notify_one();
                    }),
      inertial_reader_(participant_, dds::topics::kInertialState,
                       [this](const msg::InertialState& m, const auto&) {
                         if (m.robot_id() != config_.robot_id) return;
                         std::lock_guard<std::mutex> lock(mutex_);
                         assembler_.add(m, now_ns());
                         ++arrivals_;
                         wake_.notify_one();
                       }),
      feet_reader_(participant_, dds::topics::kFootPressure,
                   [this](const msg::FootPressure& m, const auto&) {
                     if (m.robot_id() != config_.robot_id) return;
                     std::lock_guard<std::mutex> lock(mutex_);
                     assembler_.add(m, now_ns());
                     ++arrivals_;
                     wake_.notify_one();
                   }),
      request_reader_(participant_, dds::topics::kWalkRequest,
                      [this](const msg::WalkRequest& m, const auto&) { on_request(m); }) {
  if (config_.robot_id.empty()) throw util::InputError("--robot", "", "is empty");
}

StabilityApp::~StabilityApp() = default;

void StabilityApp::on_request(const msg::WalkRequest& request) {
  if (request.robot_id() != config_.robot_id) return;
  std::lock_guard<std::mutex> lock(mutex_);
  schedule_.add(request);
}

void StabilityApp::run() {
  std::cerr << "naoloop-stability: robot " << config_.robot_id << ", controller " << config_.controller
            << ", " << config_.rate_hz << " Hz\n";
  const auto counters = answer_until_stopped();
  std::cerr << "naoloop-stability: stopped after " << counters.answered << " frames answered ("
            << counters.repeated << " repeated, " << counters.cycles_behind << " not answered), "
            << counters.falls << " falls\n";
}

void StabilityApp::restart_engine(std::uint64_t cycle) {
  ++counters_.falls;
  engine_ = walk_engines::make_walking_engine(config_.engine, model_, engine_parameters_);
  gyro_odometry_.engine_restarted();
  std::cerr << "naoloop-stability: fallen at cycle " << cycle
            << ": the engine starts again and stands; requests wait until the robot is up\n";
}

void StabilityApp::stop() {
  stop_.request();
  wake_.notify_all();
}

StabilityCounters StabilityApp::answer_until_stopped() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::uint64_t behind_reported = 0;
  std::uint64_t seen_arrivals = 0;
  auto last_report = start;
  while (!stop_.requested()) {
    if (config_.duration_s > 0.0 && Clock::now() - start >= std::chrono::duration<double>(config_.duration_s))
      break;
    std::optional<SensorFrame> frame;
    std::uint64_t skipped = 0;
    std::uint64_t newest_seen = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // Samples that arrived while the last frame was computed count: no wait for them.
      wake_.wait_for(lock, std::chrono::milliseconds(100), [&] { return arrivals_ != seen_arrivals; });
      seen_arrivals = arrivals_;
      frame = assembler_.take_newest(&skipped);
      newest_seen = assembler_.newest_seen();
    }
    if (!frame) continue;
    if (last_taken_ && frame->sequence_number <= *last_taken_) {
      if (last_answered_ && frame->sequence_number == *last_answered_) {  // the same frame again
        last_command_.stamp_ns(now_ns());
        command_writer_.write(last_command_);
        ++counters_.repeated;
      }
      continue;
    }
    // Frames never answered: complete ones dropped unread, and gaps in the sequence numbers.
    std::uint64_t missed = skipped;
    const std::uint64_t gap = last_taken_ ? frame->sequence_number - *last_taken_ : 1;
    if (gap > 1) missed = gap - 1;
    last_taken_ = frame->sequence_number;
    counters_.cycles_behind += missed;
    // A newer frame is already arriving: this one is stale (the robot has moved on); skip to it.
    // (A lockstep robot publishes the next frame only after this one's answer: never skipped.)
    if (newest_seen > frame->sequence_number) {
      ++counters_.cycles_behind;
      continue;
    }
    std::vector<msg::WalkRequest> due;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      due = schedule_.due(frame->sequence_number);
    }
    for (const auto& request : due) {
      if (fall_detector_.fallen()) {  // a robot on the floor stands; the next request after it is up
        ++counters_.requests_while_fallen;
        continue;
      }
      engine_->request(to_engine(request));
      request_in_force_ = request.request_id();
      std::cerr << "naoloop-stability: request " << request.request_id() << " ("
                << dds::motion_mode_name(request.mode()) << ", forward " << request.forward_mps()
                << " m/s) from cycle " << frame->sequence_number << "\n";
    }
    const std::uint64_t cycles = last_answered_ ? frame->sequence_number - *last_answered_ : 1;
    answer(*frame, std::min<std::uint64_t>(cycles, kMaxCyclesPerStep));
    if (counters_.cycles_behind > behind_reported && Clock::now() - last_report > std::chrono::seconds(1)) {
      std::cerr << "naoloop-stability: falling behind: " << counters_.cycles_behind - behind_reported
                << " frames not answered (total " << counters_.cycles_behind << ", last at cycle "
                << frame->sequence_number << ")\n";
      behind_reported = counters_.cycles_behind;
      last_report = Clock::now();
    }
  }
  return counters_;
}

void StabilityApp::answer(const SensorFrame& frame, std::uint64_t cycles) {
  walk::WalkSensors sensors;
  sensors.dt_s = dt_s_ * static_cast<double>(cycles);
  sensors.joint_position_rad = frame.joints.position_rad();
  sensors.fsr_kg = frame.feet.fsr_kg();
  sensors.gyro_rad_s = frame.inertial.gyro_rad_s();
  sensors.torso_roll_rad = frame.inertial.torso_roll_rad();
  sensors.torso_pitch_rad = frame.inertial.torso_pitch_rad();
  const bool was_fallen = fall_detector_.fallen();
  if (fall_detector_.update(sensors.torso_roll_rad, sensors.torso_pitch_rad, sensors.dt_s) && !was_fallen)
    restart_engine(frame.sequence_number);
  const walk::WalkOutput out = engine_->step(sensors, controller_.get());

  msg::JointCommand command;
  command.robot_id(config_.robot_id);
  command.cycle(frame.sequence_number);
  command.sensor_stamp_ns(frame.joints.stamp_ns());
  command.position_rad(out.position_rad);
  command.stiffness(out.stiffness);
  command.stamp_ns(now_ns());
  command_writer_.write(command);
  last_command_ = command;
  last_answered_ = frame.sequence_number;
  ++counters_.answered;

  msg::StabilityState state;
  state.robot_id(config_.robot_id);
  state.cycle(frame.sequence_number);
  state.stamp_ns(command.stamp_ns());
  state.controller(controller_->name());
  state.mode(to_wire(out.mode));
  state.phase(out.phase);
  state.support_foot(to_wire(out.support));
  state.step_count(out.step_count);
  state.torso_roll_error_rad(sensors.torso_roll_rad - out.reference_roll_rad);
  state.torso_pitch_error_rad(sensors.torso_pitch_rad - out.reference_pitch_rad);
  state.forward_mps(out.forward_mps);
  state.left_mps(out.left_mps);
  state.turn_rad_s(out.turn_rad_s);
  state.left_foot_height_m(out.left_foot_height_m);
  state.right_foot_height_m(out.right_foot_height_m);
  for (const auto& term : out.balance.terms) {
    if (state.terms().size() >= 32) break;  // the IDL's bound
    msg::ControllerTerm t;
    t.name(term.name);
    t.value(term.value);
    state.terms().push_back(t);
  }
  state.cycles_behind(counters_.cycles_behind);
  state.request_id(request_in_force_);
  state.compute_ms(static_cast<double>(command.stamp_ns() - frame.completed_ns) * 1e-6);
  state_writer_.write(state);
  publish_odometry(frame, sensors, out);
}

void StabilityApp::publish_odometry(const SensorFrame& frame, const walk::WalkSensors& sensors,
                                    const walk::WalkOutput& out) {
  const bool standing = out.mode == stability::MotionMode::kStand && out.forward_mps == 0.0 &&
                        out.left_mps == 0.0 && out.turn_rad_s == 0.0;
  const bool fallen = fall_detector_.fallen();
  const walk::WalkOdometry pose =
      fallen ? gyro_odometry_.hold(out.odometry)
             : gyro_odometry_.update(out.odometry, sensors.gyro_rad_s, sensors.torso_roll_rad,
                                     sensors.torso_pitch_rad, sensors.dt_s, standing);
  msg::Odometry odometry;
  odometry.robot_id(config_.robot_id);
  odometry.cycle(frame.sequence_number);
  odometry.stamp_ns(frame.joints.stamp_ns());
  odometry.engine(engine_->name());
  odometry.x_m(pose.x_m);
  odometry.y_m(pose.y_m);
  odometry.theta_rad(pose.theta_rad);
  odometry.forward_mps(out.forward_mps);
  odometry.left_mps(out.left_mps);
  odometry.turn_rad_s(out.turn_rad_s);
  odometry.fallen(fallen);
  odometry_writer_.write(odometry);
}

}  // namespace naoloop::stability_control
