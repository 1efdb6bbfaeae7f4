// naoloop-field-features end to end in one process (loopback, domain 196): a rendered image of a
// robot at a known pose, its joint state and its calibration offsets go in; the features that come
// out are where the field has them, in the robot frame, with the calibrated covariance.
#include "localization/feature_detection/feature_detection_app.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "calibration/wire/calibration_codec.h"
#include "localization/feature_detection/believed_camera.h"
#include "localization/field_render/field_renderer.h"
#include "platform/robot/nao_joints.h"
#include "support/running_app.h"

namespace naoloop::feature_detection {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr char kRobot[] = "nao-field";
constexpr std::array<double, 6> kWalkLegRad{0.0, 0.0, -0.45, 0.9, -0.45, 0.0};
constexpr double kCameraPitchCorrection_rad = 0.05;  // what the robot's calibration found

msg::JointState joint_state() {
  msg::JointState m;
  m.robot_id(kRobot);
  std::array<double, robot::kNumJoints> position{};
  for (int k = 0; k < kinematics::kLegJoints; ++k) {
    position[*robot::joint_index(kinematics::kLeftLegJointNames[static_cast<std::size_t>(k)])] =
        kWalkLegRad[static_cast<std::size_t>(k)];
    position[*robot::joint_index(kinematics::kRightLegJointNames[static_cast<std::size_t>(k)])] =
        kWalkLegRad[static_cast<std::size_t>(k)];
  }
  position[*robot::joint_index("HeadPitch")] = 0.3;
  m.position_rad(position);
  return m;
}

offsets::RobotOffsets calibrated_offsets() {
  offsets::RobotOffsets o;
  o.robot_id = kRobot;
  o.version = 1;
  o.session_id = "s1";
  o.station_id = "station";
  o.camera_top_rpy_rad = {0.0, kCameraPitchCorrection_rad, 0.0};
  o.camera_top_stddev_rad = {0.002, 0.002, 0.002};
  o.camera_bottom_stddev_rad = {0.002, 0.002, 0.002};
  o.inertial_stddev_rad = {0.002, 0.002};
  o.accepted = true;
  return o;
}

// The robot at `pose`, its top camera as it truly is (the calibration's correction is real).
field_render::FieldFrame rendered_view(const field::FieldModel& field, const field::FieldPose& pose) {
  const kinematics::NaoModel nao = kinematics::NaoModel::load_default();
  const camera::CameraIntrinsics intrinsics = camera::load_default_cameras().at("top");
  const percepts::GroundCamera truth =
      believed_camera(nao, kinematics::CameraId::kTop, intrinsics, joint_state(), std::nullopt, std::nullopt,
                      calibrated_offsets());
  const field_render::FieldRenderer renderer(field, intrinsics, 1);
  field_render::FieldRenderSettings settings;
  settings.samples_per_axis = 1;
  return renderer.render(field_render::field_from_robot(pose) * truth.robot_from_optical, {}, settings, 5);
}

msg::CameraImage image_message(const field_render::FieldFrame& frame, std::uint64_t sequence) {
  msg::CameraImage m;
  m.robot_id(kRobot);
  m.camera(msg::CAMERA_TOP);
  m.stamp_ns(1000 + sequence);
  m.sequence_number(sequence);
  m.width_px(static_cast<std::uint32_t>(frame.bgr.cols));
  m.height_px(static_cast<std::uint32_t>(frame.bgr.rows));
  m.format(msg::PIXEL_YUV422);
  const cv::Mat yuyv = frame.yuyv();
  m.data(std::vector<std::uint8_t>(yuyv.data, yuyv.data + yuyv.total() * yuyv.elemSize()));
  return m;
}

class FeaturesHeard {
 public:
  explicit FeaturesHeard(dds::Participant& p)
      : reader_(p, dds::topics::kFieldFeatures, [this](const msg::FieldFeatures& m, const auto&) {
          std::lock_guard<std::mutex> lock(mutex_);
          all_.push_back(m);
        }) {}
  std::vector<msg::FieldFeatures> all() {
    std::lock_guard<std::mutex> lock(mutex_);
    return all_;
  }

 private:
  std::mutex mutex_;
  std::vector<msg::FieldFeatures> all_;
  dds::FieldFeaturesReader reader_;
};

// The error of the message's penalty mark against the truth (robot frame); +inf without one.
double mark_error_m(const msg::FieldFeatures& m, const Eigen::Vector2d& truth_robot_m, double* stddev_m) {
  double best = std::numeric_limits<double>::infinity();
  for (const msg::FieldFeature& f : m.features()) {
    if (f.type() != msg::FEATURE_PENALTY_MARK) continue;
    const double e = (Eigen::Vector2d(f.x_m(), f.y_m()) - truth_robot_m).norm();
    if (e < best) best = e, *stddev_m = std::sqrt(f.covariance_m2()[0] + f.covariance_m2()[3]);
  }
  return best;
}

TEST(FeatureDetectionApp, PublishesTheFeaturesOfARenderedImageInTheRobotFrameThroughTheOffsets) {
  const field::FieldModel field{field::FieldDimensions{}};
  const field::FieldPose pose{-2.0, 0.1, field::kPi};
  const field_render::FieldFrame frame = rendered_view(field, pose);
  const field_render::TrueFeature* mark = nullptr;
  for (const auto& t : frame.truth.points) mark = t.type == field::FeatureType::kPenaltyMark ? &t : mark;
  ASSERT_NE(mark, nullptr) << "the view must show the penalty mark";
  const Eigen::Vector2d mark_robot_m = pose.to_robot(mark->field_m);

  const dds::DdsOptions options(196, "loopback");
  FeatureDetectionConfig config;
  config.robot_id = kRobot;
  FeatureDetectionApp app(options, config);
  dds::Participant feeder(options, "field-features-feeder");
  dds::CalibrationOffsetsWriter offsets_writer(feeder, dds::topics::kCalibrationOffsets);
  dds::JointStateWriter joints_writer(feeder, dds::topics::kJointState);
  dds::CameraImageWriter image_writer(feeder, dds::topics::kCameraImage);
  FeaturesHeard heard(feeder);
  offsets_writer.write(wire::to_message(calibrated_offsets()));
  test::RunningApp running(app);

  // Until a frame's mark is placed through the offsets (without them it is ~15 cm off).
  double error_m = std::numeric_limits<double>::infinity(), stddev_m = 0.0;
  msg::FieldFeatures found;
  const auto deadline = Clock::now() + 20s;
  for (std::uint64_t seq = 1; Clock::now() < deadline && !(error_m < 0.04); ++seq) {
    joints_writer.write(joint_state());
    image_writer.write(image_message(frame, seq));
    std::this_thread::sleep_for(100ms);
    for (const msg::FieldFeatures& m : heard.all()) {
      const double e = mark_error_m(m, mark_robot_m, &stddev_m);
      if (e < error_m) error_m = e, found = m;
    }
  }
  app.stop();
  EXPECT_LT(error_m, 0.04) << running.failure();
  EXPECT_LT(stddev_m, 0.05) << "a calibrated robot's covariance";
  EXPECT_GT(stddev_m, 0.0);
  EXPECT_EQ(found.robot_id(), kRobot);
  EXPECT_EQ(found.camera(), msg::CAMERA_TOP);
  EXPECT_EQ(found.stamp_ns(), 1000 + found.image_sequence_number());
  int lines = 0;
  for (const msg::FieldFeature& f : found.features()) {
    if (f.type() != msg::FEATURE_LINE) continue;
    ++lines;
    const Eigen::Vector2d p = pose.to_field({f.x_m(), f.y_m()});
    EXPECT_LT((field.nearest_line_point(p) - p).norm(), 0.06) << p.transpose();
  }
  EXPECT_GE(lines, 4);
}

}  // namespace
}  // namespace naoloop::feature_detection
