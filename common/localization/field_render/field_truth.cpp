#include "localization/field_render/field_truth.h"

#include <cmath>

#include "localization/field/field_pose.h"
#include "localization/percepts/ground_camera.h"

namespace naoloop::field_render {
namespace {

struct Viewer {
  const SceneGeometry& geometry;
  percepts::GroundCamera camera;  // its ground frame: the field frame
  double margin_px;

  // The pixel of a ground point in the image and in sight, else empty.
  std::optional<Eigen::Vector2d> seen(const Eigen::Vector2d& q_m) const {
    const std::optional<Eigen::Vector2d> uv = camera.pixel_of_ground(q_m);
    if (!uv || !camera.intrinsics.inside_image(*uv, margin_px)) return std::nullopt;
    const Eigen::Vector3d c = camera.centre_m();
    if (geometry.object_distance(c, Eigen::Vector3d(q_m.x(), q_m.y(), 0.0) - c) < 1.0) return std::nullopt;
    return uv;
  }
  // The first object the ray towards `p` meets before it, if any.
  std::optional<RayHit> object_before(const Eigen::Vector3d& p) const {
    RayHit hit;
    const Eigen::Vector3d c = camera.centre_m();
    if (geometry.object_distance(c, p - c, &hit) <= 1.0) return hit;
    return std::nullopt;
  }
};

std::vector<Eigen::Vector2d> circle_samples(const field::FieldModel& field, double step_m) {
  const double r = field.centre_circle_radius_m();
  const int n = std::max(8, static_cast<int>(std::ceil(2 * field::kPi * r / step_m)));
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * field::kPi * i / n;
    out.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return out;
}

void add_points(const field::FieldModel& field, const FieldScene& scene, const Viewer& viewer,
                FieldTruth* truth) {
  for (const field::FieldPoint& p : field.points()) {
    if (p.type == field::FeatureType::kCentreCircle) continue;
    if (p.type == field::FeatureType::kGoalPost) {
      const std::optional<Eigen::Vector2d> uv = viewer.camera.pixel_of_ground(p.position_m);
      if (!uv || !viewer.camera.intrinsics.inside_image(*uv, viewer.margin_px)) continue;
      const std::optional<RayHit> hit =
          viewer.object_before({p.position_m.x(), p.position_m.y(), scene.ball_radius_m});
      if (!hit || hit->material != Material::kGoal) continue;
      truth->points.push_back({p.type, p.position_m, *uv, 0.0});
      continue;
    }
    if (const std::optional<Eigen::Vector2d> uv = viewer.seen(p.position_m)) {
      truth->points.push_back({p.type, p.position_m, *uv, p.orientation_rad});
    }
  }
}

}  // namespace

FieldTruth field_truth(const field::FieldModel& field, const SceneGeometry& geometry, const FieldScene& scene,
                       const camera::CameraIntrinsics& camera,
                       const kinematics::Transformd& field_from_optical, const TruthSettings& settings) {
  const Viewer viewer{geometry, percepts::GroundCamera{field_from_optical, camera}, settings.margin_px};
  FieldTruth truth;
  add_points(field, scene, viewer, &truth);
  for (const field::LineSegment& s : field.segments()) {
    const int n = std::max(1, static_cast<int>(std::floor(s.length_m() / settings.line_step_m)));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d q = s.start_m + (s.end_m - s.start_m) * (double(i) / n);
      if (const auto uv = viewer.seen(q))
        truth.line_points.push_back({field::FeatureType::kLine, q, *uv, 0.0});
    }
  }
  const std::vector<Eigen::Vector2d> circle = circle_samples(field, settings.line_step_m);
  int circle_seen = 0;
  for (const Eigen::Vector2d& q : circle) {
    if (const auto uv = viewer.seen(q)) {
      truth.line_points.push_back({field::FeatureType::kLine, q, *uv, 0.0});
      ++circle_seen;
    }
  }
  truth.circle_fraction_seen = static_cast<double>(circle_seen) / circle.size();
  Eigen::Vector2d centre_uv;
  const Eigen::Vector3d centre_optical = field_from_optical.inverse() * Eigen::Vector3d::Zero();
  if (truth.circle_fraction_seen >= settings.min_circle_fraction &&
      camera.project(centre_optical.data(), centre_uv.data())) {
    truth.points.push_back(
        {field::FeatureType::kCentreCircle, field.centre_circle_centre_m(), centre_uv, 0.0});
  }
  if (scene.ball_m) {
    const Eigen::Vector3d centre(scene.ball_m->x(), scene.ball_m->y(), scene.ball_radius_m);
    const Eigen::Vector3d optical = field_from_optical.inverse() * centre;
    Eigen::Vector2d uv;
    const std::optional<RayHit> hit = viewer.object_before(centre);
    if (camera.project(optical.data(), uv.data()) && camera.inside_image(uv, settings.margin_px) && hit &&
        (hit->material == Material::kBallWhite || hit->material == Material::kBallBlack)) {
      truth.ball = TrueFeature{field::FeatureType::kLine, *scene.ball_m, uv, 0.0};
    }
  }
  return truth;
}

}  // namespace naoloop::field_render
