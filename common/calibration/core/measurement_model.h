// The measurement model shared by all residuals: where the torso, the camera and the second foot
// are, in the feet frame F, for measured joint angles and calibration parameters.
//
// The left leg is the support chain: its sole is at its template place T_F_lsole, so
//   T_F_torso   = T_F_lsole * T_lsole_torso(theta_left)
//   T_F_optical = T_F_torso * T_torso_optical(theta_head, camera correction)
//   T_F_rsole   = T_F_torso * T_torso_rsole(theta_right)      (predicted; the template knows it)
// with theta = q + dq (parameters.h). Everything is templated on the scalar for ceres::Jet.
#pragma once

#include <array>

#include "calibration/core/parameters.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::calibration {

// The measured joint angles of one sample, in the kinematics' leg and head order.
struct SampleKinematics {
  std::array<double, 6> left_rad{};   // element 0: the HipYawPitch reading
  std::array<double, 6> right_rad{};  // element 0: the same HipYawPitch reading
  std::array<double, 2> head_rad{};
  kinematics::CameraId camera = kinematics::CameraId::kBottom;
};

// Holds references: the NaoModel and FeetPlacement must outlive it.
class MeasurementModel {
 public:
  MeasurementModel(const kinematics::NaoModel& model, const kinematics::FeetPlacement& feet)
      : model_(&model), feet_(&feet) {}

  const kinematics::NaoModel& nao() const { return *model_; }
  const kinematics::FeetPlacement& feet() const { return *feet_; }

  // Products in place (kinematics::NaoModel::append_*): no 3x3 product of Jets is formed.
  template <typename T>
  kinematics::Transform<T> torso_in_feet(const T* p, const SampleKinematics& k) const {
    T left[6];
    true_left_leg(p, k.left_rad.data(), left);
    kinematics::Transform<T> out = feet_->left_sole_in_feet.cast<T>();
    model_->append_torso_in_sole(kinematics::Leg::kLeft, left, out);
    return out;
  }

  template <typename T>
  kinematics::Transform<T> optical_in_feet(const T* p, const SampleKinematics& k) const {
    T head[2];
    true_head(p, k.head_rad.data(), head);
    kinematics::Transform<T> out = torso_in_feet(p, k);
    model_->append_optical_in_torso(k.camera, head, camera_correction(p, k.camera), out);
    return out;
  }

  template <typename T>
  kinematics::Transform<T> right_sole_in_feet(const T* p, const SampleKinematics& k) const {
    T right[6];
    true_right_leg(p, k.right_rad.data(), right);
    kinematics::Transform<T> out = torso_in_feet(p, k);
    model_->append_sole_in_torso(kinematics::Leg::kRight, right, out);
    return out;
  }

 private:
  const kinematics::NaoModel* model_;
  const kinematics::FeetPlacement* feet_;
};

}  // namespace naoloop::calibration
