// The ground truth of a rendered field image, read only by a benchmark's judge and the tests: which
// of the field's features the camera sees, where in the image (the true camera's pixel) and where on
// the field (field frame, field/README.md).
//
// A ground point is seen when its pixel (GroundCamera::pixel_of_ground through the true camera, with
// the field frame as its ground frame) is at least margin_px inside the image and nothing standing
// on the field (ball, posts, robots) is in front of it.
//   points        L, T, X (with their orientation), penalty marks: their point seen; goal posts: the
//                 foot (the post's centre on the ground) inside the image and the post itself the
//                 first thing the ray to its foot at ball height meets; the centre circle's centre:
//                 when at least min_circle_fraction of the circle's samples are seen (its pixel may
//                 then be outside the image)
//   line_points   points every line_step_m along every line and the centre circle, seen
//   ball          the ball's centre above the ground point, its pixel that of the centre, seen when
//                 the centre's ray meets the ball first
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "calibration/camera/pinhole_camera.h"
#include "localization/field/field_model.h"
#include "localization/field_render/ray_cast.h"
#include "platform/kinematics/rigid_transform.h"

namespace naoloop::field_render {

struct TruthSettings {
  double margin_px = 2.0;
  double line_step_m = 0.1;
  double min_circle_fraction = 0.15;  // about the arc a detector needs (1 rad)
};

struct TrueFeature {
  field::FeatureType type = field::FeatureType::kLine;
  Eigen::Vector2d field_m = Eigen::Vector2d::Zero();  // on the ground
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
  double orientation_rad = 0.0;  // L, T, X: field frame (field/README.md)
};

struct FieldTruth {
  std::vector<TrueFeature> points;
  std::vector<TrueFeature> line_points;
  std::optional<TrueFeature> ball;  // type unused (kLine)
  double circle_fraction_seen = 0.0;
};

FieldTruth field_truth(const field::FieldModel& field, const SceneGeometry& geometry, const FieldScene& scene,
                       const camera::CameraIntrinsics& camera,
                       const kinematics::Transformd& field_from_optical, const TruthSettings& settings);

}  // namespace naoloop::field_render
