#include "localization/field_render/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace naoloop::field_render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinDistance = 1e-9;
// A football's pentagons seen from its centre: about 0.35 rad across from their centre to a corner.
constexpr double kPatchCos = 0.94;
// The SPL penalty mark: a cross of two bars, 100 mm long and 50 mm wide.
constexpr double kMarkHalfLength_m = 0.05;

// The smallest root s > kMinDistance of a s^2 + 2 b s + c = 0 that `accept` takes, else +inf.
template <typename Accept>
double first_root(double a, double b, double c, Accept accept) {
  if (!(a > 0.0)) return kInf;
  const double disc = b * b - a * c;
  if (disc < 0.0) return kInf;
  const double q = std::sqrt(disc);
  for (const double s : {(-b - q) / a, (-b + q) / a}) {
    if (s > kMinDistance && accept(s)) return s;
  }
  return kInf;
}

std::vector<Eigen::Vector3d> icosahedron_vertices() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v;
  for (const double a : {-1.0, 1.0}) {
    for (const double b : {-phi, phi}) {
      v.push_back(Eigen::Vector3d(0.0, a, b).normalized());
      v.push_back(Eigen::Vector3d(a, b, 0.0).normalized());
      v.push_back(Eigen::Vector3d(b, 0.0, a).normalized());
    }
  }
  return v;
}

}  // namespace

SceneGeometry::SceneGeometry(const field::FieldModel& field, const FieldScene& scene)
    : field_(field), scene_(scene), patch_directions_(icosahedron_vertices()) {
  const field::FieldDimensions& d = field.dimensions();
  carpet_half_length_m_ = d.half_length_m() + d.border_strip_m;
  carpet_half_width_m_ = d.half_width_m() + d.border_strip_m;
  for (const field::FieldPoint& post : field.points_of(field::FeatureType::kGoalPost)) {
    cylinders_.push_back({post.position_m, scene.post_radius_m, 0.0, scene.post_height_m, Material::kGoal});
  }
  if (scene.crossbar) {
    const double half_m = d.goal_post_distance_m / 2;
    for (const double x : {-d.half_length_m(), d.half_length_m()}) {
      bars_.push_back({x, scene.post_height_m, -half_m, half_m, scene.post_radius_m});
    }
  }
  for (const SceneRobot& r : scene.robots) {
    cylinders_.push_back({r.position_m, r.radius_m, 0.0, r.height_m, Material::kRobot});
  }
}

Material SceneGeometry::ground_material(const Eigen::Vector2d& p_m) const {
  if (std::abs(p_m.x()) > carpet_half_length_m_ || std::abs(p_m.y()) > carpet_half_width_m_) {
    return Material::kFloor;
  }
  const double half_width_m = field_.dimensions().line_width_m / 2;
  const double half2 = half_width_m * half_width_m;
  for (const field::LineSegment& s : field_.segments()) {
    if ((s.nearest_point(p_m) - p_m).squaredNorm() <= half2) return Material::kLine;
  }
  if (std::abs(p_m.norm() - field_.centre_circle_radius_m()) <= half_width_m) return Material::kLine;
  for (const field::FieldPoint& mark : field_.points_of(field::FeatureType::kPenaltyMark)) {
    const Eigen::Vector2d q = (p_m - mark.position_m).cwiseAbs();
    if ((q.x() <= kMarkHalfLength_m && q.y() <= half_width_m) ||
        (q.y() <= kMarkHalfLength_m && q.x() <= half_width_m)) {
      return Material::kLine;
    }
  }
  return Material::kCarpet;
}

double SceneGeometry::object_distance(const Eigen::Vector3d& o, const Eigen::Vector3d& d, RayHit* hit) const {
  double best = kInf;
  RayHit h;
  for (const Cylinder& c : cylinders_) {
    const Eigen::Vector2d rel = o.head<2>() - c.axis_m;
    const double s = first_root(d.head<2>().squaredNorm(), rel.dot(d.head<2>()),
                                rel.squaredNorm() - c.radius_m * c.radius_m, [&](double t) {
                                  const double z = o.z() + t * d.z();
                                  return z >= c.z0_m && z <= c.z1_m;
                                });
    if (s < best) {
      best = s;
      const Eigen::Vector2d n = (rel + s * d.head<2>()) / c.radius_m;
      h = {c.material, s, Eigen::Vector3d(n.x(), n.y(), 0.0)};
    }
    if (d.z() < 0.0) {  // the top cap
      const double t = (c.z1_m - o.z()) / d.z();
      if (t > kMinDistance && t < best && (rel + t * d.head<2>()).squaredNorm() <= c.radius_m * c.radius_m) {
        best = t;
        h = {c.material, t, Eigen::Vector3d::UnitZ()};
      }
    }
  }
  for (const Bar& b : bars_) {
    const Eigen::Vector2d rel(o.x() - b.x_m, o.z() - b.z_m), dir(d.x(), d.z());
    const double s = first_root(dir.squaredNorm(), rel.dot(dir), rel.squaredNorm() - b.radius_m * b.radius_m,
                                [&](double t) {
                                  const double y = o.y() + t * d.y();
                                  return y >= b.y0_m && y <= b.y1_m;
                                });
    if (s < best) {
      best = s;
      const Eigen::Vector2d n = (rel + s * dir) / b.radius_m;
      h = {Material::kGoal, s, Eigen::Vector3d(n.x(), 0.0, n.y())};
    }
  }
  if (scene_.ball_m) {
    const double r = scene_.ball_radius_m;
    const Eigen::Vector3d rel = o - Eigen::Vector3d(scene_.ball_m->x(), scene_.ball_m->y(), r);
    const double s =
        first_root(d.squaredNorm(), rel.dot(d), rel.squaredNorm() - r * r, [](double) { return true; });
    if (s < best) {
      best = s;
      const Eigen::Vector3d n = (rel + s * d) / r;
      bool black = false;
      for (const Eigen::Vector3d& p : patch_directions_) black = black || n.dot(p) > kPatchCos;
      h = {black ? Material::kBallBlack : Material::kBallWhite, s, n};
    }
  }
  if (hit != nullptr) *hit = h;
  return best;
}

RayHit SceneGeometry::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  RayHit object;
  const double s_object = object_distance(o, d, &object);
  const double s_ground = d.z() < 0.0 ? -o.z() / d.z() : kInf;
  if (s_object < s_ground) return object;
  if (s_ground == kInf) return {Material::kBackground, kInf, Eigen::Vector3d::UnitZ()};
  const Eigen::Vector3d p = o + s_ground * d;
  return {ground_material(p.head<2>()), s_ground, Eigen::Vector3d::UnitZ()};
}

}  // namespace naoloop::field_render
