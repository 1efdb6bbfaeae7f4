#include "localization/feature_detection/feature_detection_app.h"

#include <chrono>
#include <iostream>
#include <stdexcept>

#include "calibration/camera/pinhole_camera.h"
#include "calibration/wire/calibration_codec.h"
#include "calibration/wire/camera_codec.h"
#include "localization/feature_detection/believed_camera.h"
#include "localization/feature_detection/features_message.h"
#include "localization/field/field_dimensions.h"

namespace naoloop::feature_detection {
namespace {

std::string or_default(const std::string& path, const std::string& fallback) {
  return path.empty() ? fallback : path;
}

field_features::DetectorSettings detector_settings(const percepts::PerceptModels& models) {
  field_features::DetectorSettings s;
  s.orientation_stddev_rad = models.intersection_orientation_stddev_rad;
  return s;
}

}  // namespace

FeatureDetectionApp::FeatureDetectionApp(const dds::DdsOptions& dds_options,
                                         const FeatureDetectionConfig& config)
    : config_(config),
      field_(field::load_field_dimensions(or_default(config.field_file, field::default_field_path()))),
      models_(percepts::load_percept_models(
          or_default(config.percept_models, percepts::default_percept_models_path()))),
      cameras_(camera::load_camera_config(or_default(config.camera_file, camera::default_camera_path()))),
      nao_(kinematics::NaoModel::load_default()),
      detector_(field_, detector_settings(models_)),
      participant_(dds_options, "field_features" + (config.robot_id.empty() ? "" : "/" + config.robot_id)),
      writer_(participant_, dds::topics::kFieldFeatures),
      joint_reader_(participant_, dds::topics::kJointState,
                    [this](const msg::JointState& m, const auto&) {
                      if (!wanted(m.robot_id())) return;
                      std::lock_guard<std::mutex> lock(mutex_);
                      robots_[m.robot_id()].joints.add(m.stamp_ns(), m);
                    }),
      inertial_reader_(participant_, dds::topics::kInertialState,
                       [this](const msg::InertialState& m, const auto&) {
                         if (!wanted(m.robot_id())) return;
                         std::lock_guard<std::mutex> lock(mutex_);
                         robots_[m.robot_id()].inertial.add(m.stamp_ns(), m);
                       }),
      feet_reader_(participant_, dds::topics::kFootPressure,
                   [this](const msg::FootPressure& m, const auto&) {
                     if (!wanted(m.robot_id())) return;
                     std::lock_guard<std::mutex> lock(mutex_);
                     robots_[m.robot_id()].feet.add(m.stamp_ns(), m);
                   }),
      offsets_reader_(participant_, dds::topics::kCalibrationOffsets,
                      [this](const msg::CalibrationOffsets& m, const auto&) {
                        if (!wanted(m.robot_id())) return;
                        try {
                          offsets::RobotOffsets o = wire::from_message(m);
                          std::lock_guard<std::mutex> lock(mutex_);
                          robots_[m.robot_id()].offsets = std::move(o);
                        } catch (const std::exception& e) {
                          std::cerr << "naoloop-field-features: offsets of " << m.robot_id()
                                    << " refused: " << e.what() << "\n";
                        }
                      }),
      image_reader_(participant_, dds::topics::kCameraImage,
                    [this](const msg::CameraImage& image, const auto&) { on_image(image); }) {}

FeatureDetectionApp::~FeatureDetectionApp() = default;

bool FeatureDetectionApp::wanted(const std::string& robot_id) const {
  return config_.robot_id.empty() || robot_id == config_.robot_id;
}

void FeatureDetectionApp::on_image(const msg::CameraImage& image) {
  if (!wanted(image.robot_id())) return;
  std::lock_guard<std::mutex> lock(mutex_);
  pending_[{image.robot_id(), static_cast<int>(image.camera())}] = image;
  wake_.notify_one();
}

void FeatureDetectionApp::run() {
  std::cerr << "naoloop-field-features: waiting for camera images\n";
  const Counts counts = detect_until_stopped();
  std::cerr << "naoloop-field-features: stopped after " << counts.published << " images (" << counts.skipped
            << " skipped: no joint state yet)\n";
}

void FeatureDetectionApp::stop() {
  stop_.request();
  wake_.notify_all();
}

std::optional<msg::FieldFeatures> FeatureDetectionApp::process(const msg::CameraImage& image) {
  std::optional<msg::JointState> joints;
  std::optional<msg::InertialState> inertial;
  std::optional<msg::FootPressure> feet;
  offsets::RobotOffsets offsets;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = robots_.find(image.robot_id());
    if (it == robots_.end() || it->second.joints.empty()) return std::nullopt;
    joints = it->second.joints.nearest(image.stamp_ns());
    inertial = it->second.inertial.nearest(image.stamp_ns());
    feet = it->second.feet.nearest(image.stamp_ns());
    offsets = it->second.offsets;
  }
  const kinematics::CameraId id =
      image.camera() == msg::CAMERA_TOP ? kinematics::CameraId::kTop : kinematics::CameraId::kBottom;
  const auto intrinsics = cameras_.find(kinematics::camera_name(id));
  if (intrinsics == cameras_.end())
    throw std::invalid_argument("the camera file has no camera of this image");
  const cv::Mat bgr = wire::decode_image(image);
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("the field features need a colour image");
  const percepts::GroundCamera camera = believed_camera(
      nao_, id, intrinsics->second.scaled_to(bgr.cols, bgr.rows), *joints, inertial, feet, offsets);
  const percepts::CalibrationAwareModel model(
      models_.calibration_aware, percepts::uncertainty_of(offsets, models_.calibration_aware.uncalibrated));
  return features_message(image, detector_.detect(bgr, camera, id, model), model);
}

FeatureDetectionApp::Counts FeatureDetectionApp::detect_until_stopped() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Counts counts;
  while (!stop_.requested()) {
    if (config_.duration_s > 0.0 && Clock::now() - start >= std::chrono::duration<double>(config_.duration_s))
      break;
    msg::CameraImage image;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(50), [this] { return !pending_.empty(); });
      if (pending_.empty()) continue;
      auto oldest = pending_.begin();  // the oldest of the newest frames first: no camera starves
      for (auto it = pending_.begin(); it != pending_.end(); ++it) {
        if (it->second.stamp_ns() < oldest->second.stamp_ns()) oldest = it;
      }
      image = std::move(oldest->second);
      pending_.erase(oldest);
    }
    try {
      const std::optional<msg::FieldFeatures> out = process(image);
      if (!out) {
        ++counts.skipped;
        continue;
      }
      writer_.write(*out);
      ++counts.published;
    } catch (const std::exception& e) {
      std::cerr << "naoloop-field-features: image " << image.sequence_number() << " of " << image.robot_id()
                << ": " << e.what() << "\n";
    }
  }
  return counts;
}

}  // namespace naoloop::feature_detection
