#include "sensing/sensing_app.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "util/shutdown_signal.h"
#include "wire/calibration_codec.h"

namespace naoloop::sensing {
namespace {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

sim::TemplateRobotOptions robot_options(const SensingConfig& config) {
  sim::TemplateRobotOptions options;
  options.backlash_rad = config.backlash_deg * M_PI / 180.0;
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

// A write of the offsets file that was cut short (the service killed mid-write) leaves its
// temporary file (".offsets.yaml.XXXXXX", see offsets::write_atomically) beside the intact old
// file. Only this service writes there, so on start every such leftover is removed.
void remove_unfinished_writes(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.parent_path();
  std::error_code error;
  if (!fs::is_directory(dir, error)) return;
  const std::string prefix = "." + target.filename().string() + ".";
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_regular_file(error)) continue;
    if (fs::remove(entry.path(), error)) {
      std::cerr << "naoloop-sensing: removed " << entry.path().string() << ", left by an unfinished write\n";
    }
  }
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
      setup_(calibration::CalibrationSetup::load_default()),
      robot_(config.hidden_file.empty()
                 ? sim::TemplateRobot(setup_.model, feet_, config.seed, robot_options(config))
                 : sim::TemplateRobot(setup_.model, feet_, sim::load_hidden_parameters(config.hidden_file),
                                      config.seed, robot_options(config))),
      v4l2_cameras_(config.cameras == "v4l2"
                        ? std::make_unique<V4l2Cameras>(config.cameras_config, config.robot_id)
                        : nullptr),
      participant_(dds_options, "sensing/" + config.robot_id, &discovery_),
      robot_id_guard_(participant_, discovery_, config.robot_id, config.duplicate_check_s),
      joint_writer_(participant_, dds::topics::kJointState),
      inertial_writer_(participant_, dds::topics::kInertialState),
      image_writer_(participant_, dds::topics::kCameraImage),
      status_writer_(participant_, dds::topics::kCalibrationStatus),
      offsets_reader_(participant_, dds::topics::kCalibrationOffsets,
                      [this](const msg::CalibrationOffsets& m, const auto&) { on_offsets(m); }),
      command_reader_(participant_, dds::topics::kCalibrationCommand,
                      [this](const msg::CalibrationCommand& m, const auto&) { on_command(m); }),
      push_refusal_(participant_, config.robot_id,
                    "the sim backend (the calibration template) has no physics; pushes need --backend "
                    "physics") {
  if (config_.robot_id.empty()) throw std::invalid_argument("robot id is empty");
  if (!(config_.rate_hz > 0.0 && config_.rate_hz <= 1000.0)) {
    throw std::invalid_argument("rate " + std::to_string(config_.rate_hz) + " Hz is outside (0, 1000]");
  }
  if (!config_.truth_out.empty())
    write_truth(config_.truth_out, config_.robot_id, robot_.hidden_parameters_rad(),
                robot_.hidden_backlash_rad());
  const std::string path = offsets_path(config_);
  remove_unfinished_writes(path);
  if (std::filesystem::exists(path)) {
    try {
      auto stored = offsets::load_offsets(path);
      if (stored.robot_id != config_.robot_id) {
        throw std::invalid_argument("it belongs to robot '" + stored.robot_id + "'");
      }
      std::lock_guard<std::mutex> lock(offsets_mutex_);
      offsets_ = std::move(stored);
      std::cerr << "naoloop-sensing: applying stored offsets version " << offsets_->version << " from "
                << path << "\n";
    } catch (const std::exception& e) {
      // Left in place untouched; a newer valid version from the station replaces it.
      std::cerr << "naoloop-sensing: ignoring stored offsets " << path << ": " << e.what() << "\n";
    }
  }
  if (v4l2_cameras_) {
    v4l2_cameras_->start([this](msg::CameraImage& image) { image_writer_.write(image); });
  } else if (config_.image_rate_hz > 0.0) {
    const ImageEncoding encoding = image_encoding_from_name(config_.image_encoding);
    top_camera_ =
        std::make_unique<SimCamera>("top", config_.image_width_px, config_.image_height_px, encoding);
    bottom_camera_ =
        std::make_unique<SimCamera>("bottom", config_.image_width_px, config_.image_height_px, encoding);
    image_thread_ = std::thread([this] { image_loop(); });
  }
}

SensingApp::~SensingApp() {
  if (v4l2_cameras_) v4l2_cameras_->stop();
  stop_images_ = true;
  if (image_thread_.joinable()) image_thread_.join();
}

std::uint64_t SensingApp::run() {
  using Clock = std::chrono::steady_clock;
  const double dt_s = 1.0 / config_.rate_hz;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt_s));
  const auto start = Clock::now();
  auto next = start;
  std::uint64_t cycles = 0;
  while (!util::shutdown_requested()) {
    if (config_.duration_s > 0.0 && Clock::now() - start >= std::chrono::duration<double>(config_.duration_s))
      break;
    if (const std::string other = robot_id_guard_.conflict(); !other.empty()) {
      stop_images_ = true;
      throw std::runtime_error(other);
    }
    if (v4l2_cameras_ && !v4l2_cameras_->failure().empty())
      throw std::runtime_error(v4l2_cameras_->failure());
    bool settled_now = false;
    {
      std::lock_guard<std::mutex> lock(robot_mutex_);
      robot_.step(dt_s);
      if (!robot_.moving() && !reported_settled_) {
        reported_settled_ = true;
        settled_now = true;
      }
    }
    publish_cycle(cycles++);
    if (settled_now) publish_status(msg::STATE_IDLE, "settled");
    next += period;
    std::this_thread::sleep_until(next);
    if (Clock::now() - next > 10 * period) next = Clock::now();  // overloaded: do not burst to catch up
  }
  stop_images_ = true;
  return cycles;
}

void SensingApp::on_command(const msg::CalibrationCommand& command) {
  if (command.robot_id() != config_.robot_id) return;
  std::string reply;
  msg::CalibrationState state = msg::STATE_MOVING;
  {
    std::lock_guard<std::mutex> lock(robot_mutex_);
    session_id_ = command.session_id();
    command_id_ = command.command_id();
    try {
      switch (command.action()) {
        case msg::ACTION_MOVE_TO_POSE:
          robot_.command(command.joint_target_rad());
          reply = "moving to pose";
          break;
        case msg::ACTION_ABORT:
        case msg::ACTION_FINISH:
          robot_.command(robot_.standing_targets());
          state = command.action() == msg::ACTION_ABORT ? msg::STATE_ABORTED : msg::STATE_DONE;
          reply = "returning to the standing pose";
          break;
        case msg::ACTION_CAPTURE:
          state = robot_.moving() ? msg::STATE_MOVING : msg::STATE_CAPTURING;
          reply = robot_.moving() ? "still moving" : "holding still";
          break;
      }
      reported_settled_ = command.action() == msg::ACTION_CAPTURE;
    } catch (const std::exception& e) {
      state = msg::STATE_FAILED;
      reply = std::string("command rejected: ") + e.what();
    }
  }
  publish_status(state, reply);
}

void SensingApp::publish_status(msg::CalibrationState state, const std::string& message) {
  msg::CalibrationStatus status;
  status.robot_id(config_.robot_id);
  status.source("robot");
  status.state(state);
  status.message(message);
  status.stamp_ns(now_ns());
  {
    std::lock_guard<std::mutex> lock(robot_mutex_);
    status.session_id(session_id_);
    status.command_id(command_id_);
  }
  status_writer_.write(status);
}

void SensingApp::on_offsets(const msg::CalibrationOffsets& message) {
  if (message.robot_id() != config_.robot_id) return;
  if (message.version() == 0) {  // 0 means "never calibrated": no offsets to apply
    std::cerr << "naoloop-sensing: rejecting offsets without a version from station '" << message.station_id()
              << "'\n";
    return;
  }
  offsets::RobotOffsets received;
  try {
    received = wire::from_message(message);
  } catch (const std::exception& e) {
    std::cerr << "naoloop-sensing: rejecting offsets version " << message.version() << ": " << e.what()
              << "\n";
    return;
  }
  std::lock_guard<std::mutex> lock(offsets_mutex_);
  if (offsets_ && offsets_->version >= received.version) return;
  try {
    offsets::save_offsets(offsets_path(config_), received);  // stored before it is applied
  } catch (const std::exception& e) {
    std::cerr << "naoloop-sensing: cannot store offsets version " << received.version << ": " << e.what()
              << "\n";
    return;
  }
  std::cerr << "naoloop-sensing: applying offsets version " << received.version << " from station '"
            << received.station_id << "'\n";
  offsets_ = std::move(received);
}

void SensingApp::publish_cycle(std::uint64_t sequence_number) {
  const std::uint64_t stamp_ns = now_ns();
  sim::JointReading joints;
  sim::InertialReading imu;
  {
    std::lock_guard<std::mutex> lock(robot_mutex_);
    joints = robot_.read_joints();
    imu = robot_.read_inertial();
  }
  std::array<double, robot::kNumJoints> calibrated = joints.position_rad;
  std::array<double, 2> inertial_offset{};
  std::uint32_t version = 0;
  std::string offsets_station;
  std::uint64_t offsets_stamp_ns = 0;
  {
    std::lock_guard<std::mutex> lock(offsets_mutex_);
    if (offsets_) {
      for (std::size_t i = 0; i < calibrated.size(); ++i) calibrated[i] += offsets_->joint_offset_rad[i];
      inertial_offset = offsets_->inertial_offset_rad;
      version = offsets_->version;
      offsets_station = offsets_->station_id;
      offsets_stamp_ns = offsets_->stamp_ns;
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
  joint_state.offsets_version(version);  // the offsets applied above: the ones in the stored file
  joint_state.offsets_station_id(offsets_station);
  joint_state.offsets_stamp_ns(offsets_stamp_ns);
  joint_state.moving(joints.moving);
  std::array<double, robot::kNumJoints> stiffness;
  stiffness.fill(1.0);  // the template robot's servos are always fully stiff
  joint_state.stiffness(stiffness);
  joint_writer_.write(joint_state);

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

void SensingApp::image_loop() {
  using Clock = std::chrono::steady_clock;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.image_rate_hz));
  auto next = Clock::now();
  std::uint64_t frame = 0;
  while (!stop_images_ && !util::shutdown_requested()) {
    for (auto camera : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
      kinematics::Transformd pose;
      {
        std::lock_guard<std::mutex> lock(robot_mutex_);
        pose = robot_.optical_in_feet(camera);
      }
      const std::uint64_t stamp_ns = now_ns();
      const SimCamera& sim_camera = camera == kinematics::CameraId::kTop ? *top_camera_ : *bottom_camera_;
      EncodedImage image;
      try {
        image = sim_camera.render(
            pose, config_.seed * 1000003ULL + frame * 2 + (camera == kinematics::CameraId::kTop ? 0 : 1));
      } catch (const std::exception& e) {
        std::cerr << "naoloop-sensing: cannot render the " << kinematics::camera_name(camera)
                  << " camera: " << e.what() << "\n";
        continue;
      }
      msg::CameraImage m;
      m.robot_id(config_.robot_id);
      m.camera(camera == kinematics::CameraId::kTop ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM);
      m.stamp_ns(stamp_ns);
      m.sequence_number(frame);
      m.width_px(static_cast<std::uint32_t>(image.width_px));
      m.height_px(static_cast<std::uint32_t>(image.height_px));
      m.format(image.encoding == ImageEncoding::kYuv422 ? msg::PIXEL_YUV422
               : image.encoding == ImageEncoding::kBgr8 ? msg::PIXEL_BGR8
                                                        : msg::PIXEL_JPEG);
      m.data(std::move(image.bytes));
      image_writer_.write(m);
    }
    ++frame;
    next += period;
    std::this_thread::sleep_until(next);
    if (Clock::now() - next > 5 * period) next = Clock::now();
  }
}

}  // namespace naoloop::sensing
