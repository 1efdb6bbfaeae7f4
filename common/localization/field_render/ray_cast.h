// The scene as rays see it: the first surface a ray from the camera meets, in the field frame
// (field_scene.h). Surfaces: the ball (sphere), goal posts and robots (vertical cylinders, capped),
// crossbars (horizontal cylinders), then the ground (z = 0): a field line, the carpet or the floor
// beyond it; a ray meeting none of them sees the background.
//
// Ground material at a point p: a line where the distance from p to a line segment's centre line,
// or | |p - c| - R | to the centre circle, is at most half the line width, or p is inside a penalty
// mark (a cross of two 100 mm x 50 mm bars, the SPL's); carpet inside the lines plus the border
// strip; floor elsewhere.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "localization/field/field_model.h"
#include "localization/field_render/field_scene.h"

namespace naoloop::field_render {

enum class Material { kBackground, kFloor, kCarpet, kLine, kGoal, kBallWhite, kBallBlack, kRobot };
inline constexpr int kMaterialCount = 8;

struct RayHit {
  Material material = Material::kBackground;
  double distance = 0.0;                              // along the ray, in units of its direction's length
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, of the surface hit
};

class SceneGeometry {
 public:
  SceneGeometry(const field::FieldModel& field, const FieldScene& scene);

  // The first surface along origin + s direction, s > 0.
  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  // What the ground is at a point of the ground plane.
  Material ground_material(const Eigen::Vector2d& p_m) const;
  // The distance along the ray (direction's units) to the first object standing on the field (ball,
  // posts, crossbars, robots); +inf when none is hit.
  double object_distance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         RayHit* hit = nullptr) const;

 private:
  struct Cylinder {  // vertical: axis at (x, y), from z0 to z1
    Eigen::Vector2d axis_m;
    double radius_m, z0_m, z1_m;
    Material material;
  };
  struct Bar {  // horizontal, along y, at x and z, from y0 to y1
    double x_m, z_m, y0_m, y1_m, radius_m;
  };

  const field::FieldModel& field_;
  FieldScene scene_;
  std::vector<Cylinder> cylinders_;
  std::vector<Bar> bars_;
  std::vector<Eigen::Vector3d> patch_directions_;  // unit, the ball's black patches
  double carpet_half_length_m_, carpet_half_width_m_;
};

}  // namespace naoloop::field_render
