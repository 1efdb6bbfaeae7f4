#include "robot/sensing/sensing_app.h"

namespace naoloop::sensing {

SensingApp::SensingApp(const dds::DdsOptions& dds_options, const SensingConfig& config)
    : dds_options_(dds_options), config_(config) {
  check_robot_backend(config_);
}

void SensingApp::run() {
  const std::unique_ptr<RobotBackend> backend = make_robot_backend(dds_options_, config_, stop_);
  backend->run();
}

}  // namespace naoloop::sensing
