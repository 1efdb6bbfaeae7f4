// The cameras the percept tests look through: the NAO's in a walking stance, from its kinematic chain.
#pragma once

#include <array>

#include "calibration/camera/pinhole_camera.h"
#include "localization/percepts/ground_camera.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::percepts::testing {

// Knees bent as in a walk, torso upright (HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll).
inline constexpr std::array<double, 6> kWalkLegRad{0.0, 0.0, -0.45, 0.9, -0.45, 0.0};

inline const kinematics::NaoModel& nao() {
  static const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  return model;
}

inline GroundCamera camera_in_stance(kinematics::CameraId id, std::array<double, 2> head_rad,
                                     std::array<double, 3> correction_rpy_rad = {},
                                     std::array<double, 2> tilt_rp_rad = {}) {
  GroundCamera c;
  c.intrinsics = camera::load_default_cameras().at(kinematics::camera_name(id));
  c.robot_from_optical = robot_from_optical_in_stance(nao(), id, kWalkLegRad.data(), head_rad.data(),
                                                      correction_rpy_rad.data(), tilt_rp_rad.data());
  return c;
}

}  // namespace naoloop::percepts::testing
