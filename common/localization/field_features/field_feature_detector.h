// The field feature detector: from one camera image and the camera as the robot believes it placed
// (its kinematics and calibration offsets), the field's features on the ground in the robot frame,
// each a percepts::Percept with its ground covariance from a GroundCovarianceModel.
//
// REQUIRES  an 8-bit BGR image (a YUV422 frame decoded), the believed GroundCamera at the image's
//           resolution, which camera it is, a covariance model, the field model (circle radius).
// PROVIDES  line points (sampled every line_percept_step_m along each segment found), L / T / X
//           intersections with their orientation, the centre circle's centre, penalty marks, goal
//           posts (their centre on the ground), the ball (its centre's ground point); and the
//           intermediate results (line points, segments, circle) for pictures and tests.
//
// Steps: colour classes (colour_classes.h), line points on scanlines (line_points.h), circle and
// segments on the ground (line_fitting.h), intersections (intersections.h), marks, ball and posts
// (blobs.h, goal_posts.h). Everything is deterministic: one image gives one result.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "localization/field/field_model.h"
#include "localization/field_features/blobs.h"
#include "localization/field_features/detector_settings.h"
#include "localization/field_features/intersections.h"
#include "localization/field_features/line_fitting.h"
#include "localization/percepts/covariance_model.h"
#include "localization/percepts/percept.h"

namespace naoloop::field_features {

struct DetectedFeature {
  percepts::Percept percept;                        // robot frame
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  // where in the image (may be outside for a circle centre)
};

struct BallPercept {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // the centre's ground point, robot frame
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity();
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
  double radius_px = 0.0;
};

struct FeatureDetection {
  std::vector<DetectedFeature> features;
  std::vector<BallPercept> balls;
  std::vector<LinePoint> line_points;
  FieldLines lines;
  bool carpet_found = false;
};

class FieldFeatureDetector {
 public:
  FieldFeatureDetector(const field::FieldModel& field, const DetectorSettings& settings);

  const DetectorSettings& settings() const { return settings_; }

  // Throws std::invalid_argument for an image that is not CV_8UC3 or not the camera's size.
  FeatureDetection detect(const cv::Mat& bgr, const percepts::GroundCamera& camera, kinematics::CameraId id,
                          const percepts::GroundCovarianceModel& model) const;

 private:
  double circle_radius_m_;
  DetectorSettings settings_;
};

}  // namespace naoloop::field_features
