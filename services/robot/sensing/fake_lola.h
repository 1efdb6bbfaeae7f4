// `naoloop fake-lola`: serves LoLA's socket as a NAO V6 does, for tests and for users without a
// robot. A test double (library naoloop_sensing_fakes; naoloop-sensing does not link it): the robot
// behind the socket and the socket side are common/robot_io/fakes (no DDS); this adds what needs
// DDS, the sim robot's cameras:
// WRITES  naoloop/camera_image (image QoS; robot_id's key, image_rate_hz per camera) rendered from
//         the simulated robot's true camera poses, which only this process knows.
// stats_out and the counts: common/robot_io/fakes/fake_lola_server.h.
#pragma once

#include <cstdint>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/util/stop_signal.h"
#include "robot_io/fakes/fake_lola_server.h"

namespace naoloop::sensing {

using fakes::FakeLolaCounts;

struct FakeLolaConfig {
  std::string socket_path = "/tmp/robocup";
  std::string robot_kind = "standing";  // standing | physics | sim | replay
  std::string replay_file;
  std::string record_out;
  std::string stats_out;
  std::string body_id = "P0000000000000000000";
  double duration_s = 0.0;  // wall time from the start; 0: until the stop signal
  // sim only
  std::string robot_id;  // the key of the camera images
  std::uint64_t seed = 1;
  std::string hidden_file;
  std::string truth_out;
  double backlash_deg = 0.15;
  double image_rate_hz = 5.0;
  int image_width_px = 640;
  int image_height_px = 480;
  std::string image_encoding = "yuv422";
};

// Builds the robot of config.robot_kind (util::InputError for a missing --robot with sim, a
// replay file that cannot be read), its cameras (sim), and serves until `stop` or duration_s;
// returns the counts (also written to stats_out).
FakeLolaCounts run_fake_lola(const FakeLolaConfig& config, const dds::DdsOptions& dds_options,
                             const util::StopSignal& stop);

}  // namespace naoloop::sensing
