#include "localization/field_features/field_feature_detector.h"

#include <cmath>
#include <stdexcept>

#include "localization/field_features/colour_classes.h"
#include "localization/field_features/line_points.h"

namespace naoloop::field_features {
namespace {

// Line percepts along a segment: this far apart, both ends included.
constexpr double kLinePerceptStep_m = 0.3;

// The pixel of a ground point (robot frame), inside the image or not; empty behind the camera.
std::optional<Eigen::Vector2d> pixel_of(const percepts::GroundCamera& cam, const Eigen::Vector2d& ground_m) {
  const Eigen::Vector3d optical =
      cam.robot_from_optical.inverse() * Eigen::Vector3d(ground_m.x(), ground_m.y(), 0.0);
  Eigen::Vector2d uv;
  if (!cam.intrinsics.project(optical.data(), uv.data())) return std::nullopt;
  return uv;
}

struct PerceptMaker {
  const percepts::GroundCamera& camera;
  kinematics::CameraId id;
  const percepts::GroundCovarianceModel& model;
  double orientation_stddev_rad;
  double arm_m;

  void add(field::FeatureType type, const Eigen::Vector2d& ground_m, double orientation_rad,
           std::vector<DetectedFeature>* out) const {
    const std::optional<Eigen::Vector2d> uv = pixel_of(camera, ground_m);
    if (!uv) return;
    percepts::PixelFeature f;
    f.type = type;
    f.uv_px = *uv;
    if (field::has_orientation(type)) {
      const Eigen::Vector2d dir(std::cos(orientation_rad), std::sin(orientation_rad));
      const std::optional<Eigen::Vector2d> along = pixel_of(camera, ground_m + arm_m * dir);
      if (!along) return;
      f.direction_uv_px = *along;
    }
    if (const auto p = percepts::percept_from_pixel(f, camera, id, model, orientation_stddev_rad)) {
      out->push_back({*p, *uv});
    }
  }
};

void add_line_percepts(const FieldLines& lines, const PerceptMaker& make, std::vector<DetectedFeature>* out) {
  for (const GroundSegment& s : lines.segments) {
    const int n = std::max(1, static_cast<int>(std::round(s.length_m() / kLinePerceptStep_m)));
    for (int i = 0; i <= n; ++i) {
      make.add(field::FeatureType::kLine, s.start_m + (s.end_m - s.start_m) * (double(i) / n), 0.0, out);
    }
  }
}

}  // namespace

FieldFeatureDetector::FieldFeatureDetector(const field::FieldModel& field, const DetectorSettings& settings)
    : circle_radius_m_(field.centre_circle_radius_m()), settings_(settings) {}

FeatureDetection FieldFeatureDetector::detect(const cv::Mat& bgr, const percepts::GroundCamera& camera,
                                              kinematics::CameraId id,
                                              const percepts::GroundCovarianceModel& model) const {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("field features: the image must be 8-bit BGR");
  if (bgr.cols != camera.intrinsics.width_px || bgr.rows != camera.intrinsics.height_px) {
    throw std::invalid_argument("field features: the image is not the camera's size");
  }
  const DetectorSettings& s = settings_;
  FeatureDetection out;
  const int first_row = first_ground_row(camera, s.line_points.max_range_m);
  const ColourImage colours = classify_colours(bgr, 0, s.colour);
  out.carpet_found = colours.carpet_found;
  if (!colours.carpet_found) return out;
  out.line_points = find_line_points(colours, camera, first_row, s.line_points);
  out.lines = fit_field_lines(out.line_points, circle_radius_m_, camera, colours.classes,
                              s.intersections.open_margin_px, s.line_points.max_range_m, s.line_fit);
  const PerceptMaker make{camera, id, model, s.orientation_stddev_rad, s.intersections.arm_m};
  add_line_percepts(out.lines, make, &out.features);
  for (const GroundIntersection& x : find_intersections(out.lines, circle_radius_m_, s.intersections)) {
    make.add(x.type, x.position_m, x.orientation_rad, &out.features);
  }
  if (out.lines.circle)
    make.add(field::FeatureType::kCentreCircle, out.lines.circle->centre_m, 0.0, &out.features);
  const Blobs blobs = find_blobs(colours, camera, first_row, s.blobs);
  for (const GroundBlob& m : blobs.penalty_marks)
    make.add(field::FeatureType::kPenaltyMark, m.ground_m, 0.0, &out.features);
  for (const GroundBlob& p : blobs.posts)
    make.add(field::FeatureType::kGoalPost, p.ground_m, 0.0, &out.features);
  for (const GroundBlob& b : blobs.balls) {
    std::vector<DetectedFeature> one;
    make.add(field::FeatureType::kPenaltyMark, b.ground_m, 0.0,
             &one);  // a point on the ground: its covariance
    if (one.empty()) continue;
    out.balls.push_back({b.ground_m, one.front().percept.covariance_m2, b.uv_px, b.radius_px});
  }
  return out;
}

}  // namespace naoloop::field_features
