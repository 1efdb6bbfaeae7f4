#include "localization/percepts/percept.h"

#include <cmath>

namespace naoloop::percepts {

std::optional<Percept> percept_from_pixel(const PixelFeature& feature, const GroundCamera& camera,
                                          kinematics::CameraId id, const GroundCovarianceModel& model,
                                          double orientation_stddev_rad) {
  const std::optional<GroundRay> g = ground_ray(camera, feature.uv_px);
  if (!g) return std::nullopt;
  Percept p;
  p.type = feature.type;
  p.position_m = g->ground.head<2>();
  p.independent_covariance_m2 = model.independent_covariance(camera, *g, feature.uv_px);
  p.shared_jacobian = shared_jacobian(camera, id, *g);
  p.covariance_m2 = p.independent_covariance_m2 + p.shared_jacobian *
                                                      model.shared_variance_rad2().asDiagonal() *
                                                      p.shared_jacobian.transpose();
  if (field::has_orientation(feature.type)) {
    const std::optional<Eigen::Vector2d> along = camera.ground_of_pixel(feature.direction_uv_px);
    if (!along) return std::nullopt;
    const Eigen::Vector2d d = *along - p.position_m;
    p.orientation_rad = std::atan2(d.y(), d.x());
    p.orientation_stddev_rad = orientation_stddev_rad;
  }
  return p;
}

}  // namespace naoloop::percepts
