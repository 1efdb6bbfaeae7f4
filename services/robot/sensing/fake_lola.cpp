#include "robot/sensing/fake_lola.h"

#include <memory>
#include <stdexcept>

#include "calibration/offsets/robot_offsets.h"
#include "platform/dds/messages.h"
#include "platform/util/input_error.h"
#include "robot/sensing/sim_camera_stream.h"

namespace naoloop::sensing {
namespace {

// The test rig's record of the hidden parameters (the format of rig::load_hidden_parameters).
void write_truth(const std::string& path, const std::string& robot_id,
                 const calibration::ParamVector& hidden) {
  std::string text = "# hidden parameters of simulated robot " + robot_id +
                     " behind fake LoLA (test rig only)\noffsets_deg:\n";
  for (int p = 0; p < calibration::kNumParams; ++p) {
    char line[96];
    std::snprintf(line, sizeof(line), "  %s: %.12f\n", calibration::kParamNames[p], hidden[p] * 180.0 / M_PI);
    text += line;
  }
  offsets::write_atomically(path, text);
}

// The robot's two cameras: rendered from the simulated robot's true camera poses and published by
// a participant of their own.
class CameraPublisher {
 public:
  CameraPublisher(const dds::DdsOptions& dds_options, const FakeLolaConfig& config,
                  fakes::SimLolaRobot& robot)
      : participant_(dds_options, "fake-lola-cameras/" + config.robot_id),
        writer_(participant_, dds::topics::kCameraImage),
        stream_(
            writer_,
            SimCameraStreamConfig{config.robot_id, config.seed, config.image_rate_hz, config.image_width_px,
                                  config.image_height_px, config.image_encoding, "naoloop fake-lola"},
            [&robot](kinematics::CameraId camera) { return robot.camera_pose(camera); }) {}

 private:
  dds::Participant participant_;
  dds::CameraImageWriter writer_;
  SimCameraStream stream_;  // last: it writes on writer_
};

// The robot behind the socket; `sim` is set for the sim robot (its cameras need it).
std::unique_ptr<fakes::FakeLolaRobot> make_robot(const FakeLolaConfig& config, fakes::SimLolaRobot** sim) {
  if (config.robot_kind == "standing") return fakes::make_standing_robot(config.body_id);
  if (config.robot_kind == "replay") return fakes::make_replay_robot(config.replay_file);
  if (config.robot_kind == "physics") {
#ifdef NAOLOOP_HAVE_PHYSICS
    return fakes::make_physics_robot(config.body_id, config.seed);
#else
    throw util::InputError("--physics", "", "this build has no physics simulation");
#endif
  }
  if (config.robot_kind != "sim")
    throw std::invalid_argument("unknown fake robot '" + config.robot_kind + "'");
  if (config.robot_id.empty())
    throw util::InputError("--robot", "", "is required with --sim (the images' key)");
  auto robot = std::make_unique<fakes::SimLolaRobot>(config.body_id, config.seed, config.backlash_deg,
                                                     config.hidden_file);
  if (!config.truth_out.empty())
    write_truth(config.truth_out, config.robot_id, robot->hidden_parameters_rad());
  *sim = robot.get();
  return robot;
}

}  // namespace

FakeLolaCounts run_fake_lola(const FakeLolaConfig& config, const dds::DdsOptions& dds_options,
                             const util::StopSignal& stop) {
  fakes::SimLolaRobot* sim = nullptr;
  const std::unique_ptr<fakes::FakeLolaRobot> robot = make_robot(config, &sim);
  std::unique_ptr<CameraPublisher> cameras;
  if (sim != nullptr && config.image_rate_hz > 0.0)
    cameras = std::make_unique<CameraPublisher>(dds_options, config, *sim);
  const fakes::FakeLolaServerConfig server{config.socket_path, config.record_out, config.stats_out,
                                           config.duration_s, config.robot_kind};
  return fakes::serve_fake_lola(server, *robot, stop);
}

}  // namespace naoloop::sensing
