// Synthetic camera images of the SPL field: what a NAO's camera sees from any pose, through the
// camera sensor every renderer of this project shares (calibration/vision/sensor_model.h), and the
// ground truth of the frame for a benchmark's judge.
//
// REQUIRES  the field model, a camera (intrinsics at the render resolution) placed in the field
//           frame (T_field_optical: optical frame of camera/pinhole_camera.h -> field frame, field
//           frame of common/localization/field/README.md), a scene (field_scene.h), settings, a seed.
// PROVIDES  an 8-bit BGR image (YUV422 in the sensor when the settings ask, as the NAO delivers it;
//           FieldFrame::yuyv() gives the YUYV bytes), the true features of the frame (field_truth.h).
//
// Each pixel averages samples_per_axis^2 rays through its square (the pixel grid mapped through the
// inverse distortion once per renderer); each ray is cast into the scene (ray_cast.h). White objects
// are shaded by a light from above, lambertian with an ambient part; the ground is flat-lit.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "calibration/camera/pinhole_camera.h"
#include "calibration/vision/sensor_model.h"
#include "localization/field/field_model.h"
#include "localization/field/field_pose.h"
#include "localization/field_render/field_scene.h"
#include "localization/field_render/field_truth.h"
#include "platform/kinematics/rigid_transform.h"

namespace naoloop::field_render {

struct FieldRenderSettings : vision::SensorSettings {
  SceneColours colours;
  int samples_per_axis = 2;  // anti-aliasing: rays per pixel = samples_per_axis^2 (1..4)
  TruthSettings truth;

  void validate() const;  // throws std::invalid_argument naming the setting
};

struct FieldFrame {
  cv::Mat bgr;  // CV_8UC3
  FieldTruth truth;
  vision::SensorDraw sensor;  // the values drawn for this frame

  cv::Mat yuyv() const;  // CV_8UC2, Y0 U Y1 V (calibration/vision/yuv422.h)
};

// T_field_robot of a robot pose (the robot frame of common/localization/percepts/README.md on the
// ground): a camera placed in the robot frame is in the field at field_from_robot(pose) * T_robot_optical.
kinematics::Transformd field_from_robot(const field::FieldPose& pose);

class FieldRenderer {
 public:
  // `camera` is at the resolution to render; the rays of its sample grid are computed here.
  // Throws std::invalid_argument for an invalid camera or samples_per_axis outside 1..4.
  FieldRenderer(const field::FieldModel& field, camera::CameraIntrinsics camera, int samples_per_axis);

  const camera::CameraIntrinsics& camera() const { return camera_; }

  // Throws std::invalid_argument for a camera on or below the ground, settings out of range, or
  // settings asking for another samples_per_axis than the renderer's.
  FieldFrame render(const kinematics::Transformd& field_from_optical, const FieldScene& scene,
                    const FieldRenderSettings& settings, std::uint64_t seed) const;

 private:
  cv::Mat linear_scene(const kinematics::Transformd& field_from_optical, const SceneGeometry& geometry,
                       const FieldRenderSettings& settings, double saturation) const;

  const field::FieldModel& field_;
  camera::CameraIntrinsics camera_;
  int samples_;
  cv::Mat sample_rays_;  // (h n) x (w n) CV_32FC2: normalised undistorted coordinates; NaN: no ray
};

}  // namespace naoloop::field_render
