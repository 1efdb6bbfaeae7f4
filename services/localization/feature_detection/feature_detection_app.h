// The field feature service: finds the field's features in each camera image, through the camera
// the robot believes it has, and publishes them on the ground with their covariance.
//
// READS   naoloop/camera_image         (CameraImage; every robot, or one with --robot)
//         naoloop/joint_state          (JointState: the head and leg angles placing the camera)
//         naoloop/inertial_state       (InertialState: the torso's roll and pitch; zero until one comes)
//         naoloop/foot_pressure        (FootPressure: which foot carries the robot; the lower sole until
//                                       one comes)
//         (each image placed with the samples stamped nearest its exposure: stamped_history.h)
//         naoloop/calibration_offsets  (CalibrationOffsets: the cameras' corrections and their standard
//                                       deviations; an uncalibrated robot's defaults until one comes)
// WRITES  naoloop/field_features       (FieldFeatures: per image, the features in the robot frame with
//                                       their covariance, the calibration-aware model's)
// PARAMETERS
//   robot_id        only this robot's images (empty: all)
//   field_file      the field (config/field/spl_field.yaml)
//   percept_models  the covariance models (config/localization/percept_models.yaml)
//   camera_file     the intrinsics (config/cameras/nao_v6.yaml), scaled to each image's size
// An image of a robot whose joint state has not come yet is skipped (counted on stderr at the end).
// Frames are processed newest first per robot and camera, as the marker detection service does.
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "calibration/offsets/robot_offsets.h"
#include "localization/feature_detection/stamped_history.h"
#include "localization/field/field_model.h"
#include "localization/field_features/field_feature_detector.h"
#include "localization/percepts/percept_models_file.h"
#include "platform/dds/messages.h"
#include "platform/kinematics/nao_model.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"

namespace naoloop::feature_detection {

struct FeatureDetectionConfig {
  std::string robot_id;        // empty: every robot
  std::string field_file;      // empty: the default
  std::string percept_models;  // empty: the default
  std::string camera_file;     // empty: the default
  double duration_s = 0.0;
};

class FeatureDetectionApp final : public util::Application {
 public:
  // Throws util::InputError for a bad field, models or camera file.
  FeatureDetectionApp(const dds::DdsOptions& dds_options, const FeatureDetectionConfig& config);
  ~FeatureDetectionApp() override;

  void run() override;
  void stop() override;

 private:
  struct RobotState {
    StampedHistory<msg::JointState> joints;
    StampedHistory<msg::InertialState> inertial;
    StampedHistory<msg::FootPressure> feet;
    offsets::RobotOffsets offsets;  // version 0 until the robot's offsets come
  };
  struct Counts {
    std::uint64_t published = 0, skipped = 0;
  };

  bool wanted(const std::string& robot_id) const;
  void on_image(const msg::CameraImage& image);
  Counts detect_until_stopped();
  // The features of one image; empty when the robot's joint state has not come.
  std::optional<msg::FieldFeatures> process(const msg::CameraImage& image);

  util::StopSignal stop_;
  FeatureDetectionConfig config_;
  field::FieldModel field_;
  percepts::PerceptModels models_;
  std::map<std::string, camera::CameraIntrinsics> cameras_;
  kinematics::NaoModel nao_;
  field_features::FieldFeatureDetector detector_;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::pair<std::string, int>, msg::CameraImage> pending_;  // newest per robot and camera
  std::map<std::string, RobotState> robots_;

  dds::Participant participant_;
  dds::FieldFeaturesWriter writer_;
  dds::JointStateReader joint_reader_;  // the readers last: their callbacks use the members above
  dds::InertialStateReader inertial_reader_;
  dds::FootPressureReader feet_reader_;
  dds::CalibrationOffsetsReader offsets_reader_;
  dds::CameraImageReader image_reader_;
};

}  // namespace naoloop::feature_detection
