#include "robot/sensing/sim_backend.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <thread>

#include "robot/sensing/wall_clock.h"

namespace naoloop::sensing {
namespace {

rig::TemplateRobotOptions robot_options(const SensingConfig& config) {
  rig::TemplateRobotOptions options;
  options.backlash_rad = config.sim.backlash_deg * M_PI / 180.0;
  return options;
}

// The test rig's record of the hidden parameters, for comparisons after a calibration.
void write_truth(const std::string& path, const std::string& robot_id, const calibration::ParamVector& hidden,
                 const std::array<double, robot::kNumJoints>& backlash) {
  std::string text =
      "# hidden parameters of simulated robot " + robot_id + " (test rig only)\noffsets_deg:\n";
  for (int p = 0; p < calibration::kNumParams; ++p) {
    char line[96];
    std::snprintf(line, sizeof(line), "  %s: %.12f\n", calibration::kParamNames[p], hidden[p] * 180.0 / M_PI);
    text += line;
  }
  std::string play;
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
    if (backlash[j] <= 0.0) continue;
    char line[96];
    std::snprintf(line, sizeof(line), "  %s: %.12f\n", std::string(robot::kJointNames[j]).c_str(),
                  backlash[j] * 180.0 / M_PI);
    play += line;
  }
  if (!play.empty()) text += "backlash_deg:\n" + play;
  offsets::write_atomically(path, text);
}

}  // namespace

SensingConfig SimBackend::checked(const SensingConfig& config) {
  if (config.robot_id.empty()) throw std::invalid_argument("robot id is empty");
  const double rate_hz = config.rate_hz.value_or(kSimRateHz);
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) {
    throw std::invalid_argument("rate " + std::to_string(rate_hz) + " Hz is outside (0, 1000]");
  }
  return config;
}

SimBackend::SimBackend(const dds::DdsOptions& dds_options, const SensingConfig& config,
                       const util::StopSignal& stop)
    : config_(checked(config)),
      rate_hz_(config.rate_hz.value_or(kSimRateHz)),
      stop_(stop),
      setup_(calibration::CalibrationSetup::load_default()),
      robot_(config.sim.hidden_file.empty()
                 ? rig::TemplateRobot(setup_.model, feet_, config.seed, robot_options(config))
                 : rig::TemplateRobot(setup_.model, feet_,
                                      rig::load_hidden_parameters(config.sim.hidden_file), config.seed,
                                      robot_options(config))),
      v4l2_cameras_(config.cameras == "v4l2"
                        ? std::make_unique<V4l2Cameras>(config.cameras_config, config.robot_id)
                        : nullptr),
      participant_(dds_options, "sensing/" + config.robot_id, &discovery_),
      robot_id_guard_(participant_, discovery_, config.robot_id, config.duplicate_check_s, stop),
      samples_(participant_, config.robot_id, false),
      image_writer_(participant_, dds::topics::kCameraImage),
      calibration_(participant_, config.robot_id, robot_offsets_path(config.config_dir, config.robot_id),
                   {/*report_unversioned_offsets=*/true, /*remove_unfinished_writes=*/true}),
      command_reader_(participant_, dds::topics::kCalibrationCommand,
                      [this](const msg::CalibrationCommand& m, const auto&) { on_command(m); }),
      push_refusal_(participant_, config.robot_id,
                    "the sim backend (the calibration template) has no physics; pushes need --backend "
                    "physics") {
  if (!config_.truth_out.empty())
    write_truth(config_.truth_out, config_.robot_id, robot_.hidden_parameters_rad(),
                robot_.hidden_backlash_rad());
  if (v4l2_cameras_) {
    v4l2_cameras_->start([this](msg::CameraImage& image) { image_writer_.write(image); });
  } else if (config_.sim.image_rate_hz > 0.0) {
    sim_images_ = std::make_unique<SimCameraStream>(
        image_writer_,
        SimCameraStreamConfig{config_.robot_id, config_.seed, config_.sim.image_rate_hz,
                              config_.sim.image_width_px, config_.sim.image_height_px,
                              config_.sim.image_encoding, "naoloop-sensing"},
        [this](kinematics::CameraId camera) {
          std::lock_guard<std::mutex> lock(robot_mutex_);
          return robot_.optical_in_feet(camera);
        });
  }
}

SimBackend::~SimBackend() {
  if (v4l2_cameras_) v4l2_cameras_->stop();
  sim_images_.reset();
}

std::uint64_t SimBackend::run() {
  std::cerr << "naoloop-sensing: robot " << config_.robot_id << " publishing at " << rate_hz_ << " Hz\n";
  const auto cycles = publish_until_stopped();
  std::cerr << "naoloop-sensing: stopped after " << cycles << " cycles\n";
  return cycles;
}

std::uint64_t SimBackend::publish_until_stopped() {
  using Clock = std::chrono::steady_clock;
  const double dt_s = 1.0 / rate_hz_;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt_s));
  const auto start = Clock::now();
  auto next = start;
  std::uint64_t cycles = 0;
  while (!stop_.requested()) {
    if (config_.duration_s > 0.0 && Clock::now() - start >= std::chrono::duration<double>(config_.duration_s))
      break;
    if (const std::string other = robot_id_guard_.conflict(); !other.empty()) {
      if (sim_images_) sim_images_->stop();
      throw std::runtime_error(other);
    }
    if (v4l2_cameras_ && !v4l2_cameras_->failure().empty())
      throw std::runtime_error(v4l2_cameras_->failure());
    std::optional<RobotCalibrationLink::AnsweredCommand> settled;  // the command the robot settled for
    {
      std::lock_guard<std::mutex> lock(robot_mutex_);
      robot_.step(dt_s);
      if (!robot_.moving() && !reported_settled_) {
        reported_settled_ = true;
        settled = calibration_.answered_command();
      }
    }
    publish_cycle(cycles++);
    if (settled) calibration_.publish_status(msg::STATE_IDLE, "settled", *settled);
    next += period;
    std::this_thread::sleep_until(next);
    if (Clock::now() - next > 10 * period) next = Clock::now();  // overloaded: do not burst to catch up
  }
  if (sim_images_) sim_images_->stop();
  return cycles;
}

void SimBackend::on_command(const msg::CalibrationCommand& command) {
  if (command.robot_id() != config_.robot_id) return;
  CalibrationReply reply;
  RobotCalibrationLink::AnsweredCommand answered;
  {
    std::lock_guard<std::mutex> lock(robot_mutex_);
    calibration_.answer_command(command.session_id(), command.command_id());
    answered = calibration_.answered_command();
    reply = execute_calibration_command(command, *this, "returning to the standing pose");
    if (reply.executed) reported_settled_ = command.action() == msg::ACTION_CAPTURE;
  }
  calibration_.publish_status(reply.state, reply.message, answered);
}

void SimBackend::move_to_pose(const std::array<double, robot::kNumJoints>& joint_target_rad,
                              const std::array<double, robot::kNumJoints>& joint_approach_rad) {
  robot_.command(joint_target_rad, joint_approach_rad);
}

void SimBackend::return_from_session() { robot_.command(robot_.standing_targets()); }

bool SimBackend::pose_moving() const { return robot_.moving(); }

void SimBackend::publish_cycle(std::uint64_t sequence_number) {
  const std::uint64_t stamp_ns = wall_clock_ns();
  RobotSample sample;
  {
    std::lock_guard<std::mutex> lock(robot_mutex_);
    const rig::JointReading joints = robot_.read_joints();
    const rig::InertialReading imu = robot_.read_inertial();
    sample.position_rad = joints.position_rad;
    sample.commanded_rad = joints.commanded_rad;
    std::copy(joints.current_a.begin(), joints.current_a.end(), sample.current_a.begin());
    std::copy(joints.temperature_c.begin(), joints.temperature_c.end(), sample.temperature_c.begin());
    sample.moving = joints.moving;
    sample.torso_roll_rad = imu.torso_roll_rad;
    sample.torso_pitch_rad = imu.torso_pitch_rad;
    sample.gyro_rad_s = imu.gyro_rad_s;
    sample.accel_m_s2 = imu.accel_m_s2;
  }
  sample.stiffness.fill(1.0);  // the template robot's servos are always fully stiff
  samples_.publish(stamp_ns, sequence_number, sample, calibration_.applied());
}

}  // namespace naoloop::sensing
