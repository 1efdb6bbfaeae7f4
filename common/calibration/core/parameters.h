// The calibration parameters: joint offsets, camera rotation corrections, inertial offsets.
//
// Joint model (the MRL-SPL report's convention): true angle = measured angle + offset,
//   theta_i = q_i + dq_i.
// HipYawPitch: the NAO has ONE motor and ONE encoder for both hip yaw-pitch joints, so there is one
// measured value q_hyp (wire name LHipYawPitch) and one shared offset:
//   theta_LHipYawPitch = q_hyp + dq_HipYawPitch
//   theta_RHipYawPitch = q_hyp + dq_HipYawPitch + dq_RHipYawPitchDelta
// RHipYawPitchDelta (off by default) models a mechanical twist of the linkage between the two
// hip joints; with it on, the 12 leg parameters correspond to the report's "6 per leg".
// Camera corrections: rotations (x, y, z) about the camera body frame's axes (see
// kinematics/nao_model.h). Inertial offsets: reading = true torso angle + offset (roll, pitch).
// All values in radians inside the library.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "platform/kinematics/nao_model.h"

namespace naoloop::calibration {

enum Param : int {
  kHipYawPitch,
  kLHipRoll,
  kLHipPitch,
  kLKneePitch,
  kLAnklePitch,
  kLAnkleRoll,
  kRHipRoll,
  kRHipPitch,
  kRKneePitch,
  kRAnklePitch,
  kRAnkleRoll,
  kRHipYawPitchDelta,
  kHeadYaw,
  kHeadPitch,
  kTopCameraX,
  kTopCameraY,
  kTopCameraZ,
  kBottomCameraX,
  kBottomCameraY,
  kBottomCameraZ,
  kImuRoll,
  kImuPitch,
  kNumParams
};

inline constexpr std::array<const char*, kNumParams> kParamNames = {
    "HipYawPitch",   "LHipRoll",      "LHipPitch",  "LKneePitch",  "LAnklePitch", "LAnkleRoll",
    "RHipRoll",      "RHipPitch",     "RKneePitch", "RAnklePitch", "RAnkleRoll",  "RHipYawPitchDelta",
    "HeadYaw",       "HeadPitch",     "TopCameraX", "TopCameraY",  "TopCameraZ",  "BottomCameraX",
    "BottomCameraY", "BottomCameraZ", "ImuRoll",    "ImuPitch"};

using ParamVector = std::array<double, kNumParams>;  // rad
using ParamMask = std::array<bool, kNumParams>;

std::optional<int> param_from_name(std::string_view name);
// One line for people: what the parameter is and what it applies to.
const char* param_description(int param);
bool is_leg_param(int param);
bool is_camera_param(int param);
inline bool is_head_param(int param) { return param == kHeadYaw || param == kHeadPitch; }
inline bool is_imu_param(int param) { return param == kImuRoll || param == kImuPitch; }

// How HipYawPitch is parameterised, for the outputs.
std::string hip_yaw_pitch_model(const ParamMask& enabled);

// True joint angles from measured ones (leg arrays in kinematics' leg order; the right leg's
// element 0 is the shared HipYawPitch reading).
template <typename T>
void true_left_leg(const T* p, const double* measured, T* out) {
  out[0] = T(measured[0]) + p[kHipYawPitch];
  for (int i = 1; i < 6; ++i) out[i] = T(measured[i]) + p[kLHipRoll + i - 1];
}
template <typename T>
void true_right_leg(const T* p, const double* measured, T* out) {
  out[0] = T(measured[0]) + p[kHipYawPitch] + p[kRHipYawPitchDelta];
  for (int i = 1; i < 6; ++i) out[i] = T(measured[i]) + p[kRHipRoll + i - 1];
}
template <typename T>
void true_head(const T* p, const double* measured, T* out) {
  out[0] = T(measured[0]) + p[kHeadYaw];
  out[1] = T(measured[1]) + p[kHeadPitch];
}
template <typename T>
const T* camera_correction(const T* p, kinematics::CameraId camera) {
  return p + (camera == kinematics::CameraId::kTop ? kTopCameraX : kBottomCameraX);
}

}  // namespace naoloop::calibration
