// Shared fixtures for the planning tests: the project's set-up and the pose-set fixtures.
#pragma once

#include <cmath>
#include <string>

#include "calibration/core/settings.h"
#include "calibration/pose_planning/pose_file.h"

namespace naoloop::pose_planning::testing {

constexpr double kDeg = M_PI / 180.0;

inline const calibration::CalibrationSetup& default_setup() {
  static const calibration::CalibrationSetup setup = calibration::CalibrationSetup::load_default();
  return setup;
}

// tests/calibration/pose_planning/poses/<name>.yaml
inline std::string fixture(const std::string& name) {
  return std::string(NAOLOOP_SOURCE_DIR) + "/tests/calibration/pose_planning/poses/" + name + ".yaml";
}

// The configured settings with the top camera's corrections disabled (the fixtures use the bottom
// camera only).
inline calibration::CalibrationSettings settings_without_top_camera() {
  calibration::CalibrationSettings s = calibration::load_default_settings();
  s.enabled[calibration::kTopCameraX] = s.enabled[calibration::kTopCameraY] =
      s.enabled[calibration::kTopCameraZ] = false;
  return s;
}

}  // namespace naoloop::pose_planning::testing
