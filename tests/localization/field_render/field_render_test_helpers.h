// Cameras the field-image tests look through: a camera at a point of the field frame looking along a
// heading, pitched down (the camera body frame of common/localization/percepts/README.md).
#pragma once

#include <cmath>

#include "calibration/camera/pinhole_camera.h"
#include "localization/field/field_model.h"
#include "platform/kinematics/rigid_transform.h"

namespace naoloop::field_render::testing {

// T_field_optical of a camera at (x, y, z) whose optical axis points along `yaw_rad` (from +x,
// counter-clockwise) and `pitch_down_rad` below the horizon.
inline kinematics::Transformd look(double x_m, double y_m, double z_m, double yaw_rad,
                                   double pitch_down_rad) {
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // columns: optical x, y, z in the body frame
  kinematics::Transformd t = kinematics::Transformd::FromRotation(
      kinematics::rotation_z(yaw_rad) * kinematics::rotation_y(pitch_down_rad) * body_from_optical);
  t.translation = Eigen::Vector3d(x_m, y_m, z_m);
  return t;
}

inline const field::FieldModel& spl_field() {
  static const field::FieldModel model{field::FieldDimensions{}};
  return model;
}

inline camera::CameraIntrinsics top_camera() { return camera::load_default_cameras().at("top"); }

}  // namespace naoloop::field_render::testing
