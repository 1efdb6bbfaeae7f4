#include "localization/amcl/pose_estimate.h"

#include <cmath>
#include <map>
#include <tuple>

namespace naoloop::amcl {
namespace {

struct Mean {
  field::FieldPose pose;
  double weight = 0.0;
};

// The weighted mean of the particles accepted by `inside`, headings around `reference_rad`.
template <typename Inside>
Mean weighted_mean(const std::vector<Particle>& particles, double reference_rad, Inside inside) {
  double w = 0.0, x = 0.0, y = 0.0, dtheta = 0.0;
  for (const Particle& p : particles) {
    if (!inside(p.pose)) continue;
    w += p.weight;
    x += p.weight * p.pose.x_m;
    y += p.weight * p.pose.y_m;
    dtheta += p.weight * field::wrap_angle_rad(p.pose.theta_rad - reference_rad);
  }
  Mean m;
  m.weight = w;
  if (w > 0.0) m.pose = {x / w, y / w, field::wrap_angle_rad(reference_rad + dtheta / w)};
  return m;
}

}  // namespace

namespace {

auto within(const field::FieldPose& centre, double radius_m, double radius_rad) {
  return [centre, radius_m, radius_rad](const field::FieldPose& q) {
    return (q.position_m() - centre.position_m()).norm() <= radius_m &&
           std::abs(field::wrap_angle_rad(q.theta_rad - centre.theta_rad)) <= radius_rad;
  };
}

// The weighted mean of the heaviest cell of radius_m x radius_m x radius_rad.
Mean heaviest_cell_mean(const std::vector<Particle>& particles, double radius_m, double radius_rad) {
  std::map<std::tuple<long, long, long>, double> cells;
  for (const Particle& p : particles) {
    const auto key = std::make_tuple(std::lround(p.pose.x_m / radius_m), std::lround(p.pose.y_m / radius_m),
                                     std::lround(p.pose.theta_rad / radius_rad));
    cells[key] += p.weight;
  }
  const auto heaviest = std::max_element(cells.begin(), cells.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
  // Plain names, not a structured binding: a lambda cannot capture one in C++17.
  const long cx = std::get<0>(heaviest->first), cy = std::get<1>(heaviest->first),
             ct = std::get<2>(heaviest->first);
  const double reference = field::wrap_angle_rad(static_cast<double>(ct) * radius_rad);
  return weighted_mean(particles, reference, [&](const field::FieldPose& q) {
    return std::lround(q.x_m / radius_m) == cx && std::lround(q.y_m / radius_m) == cy &&
           std::lround(q.theta_rad / radius_rad) == ct;
  });
}

// From `start`, twice the weighted mean of every particle within the radii of the last mean.
Mean recentred(const std::vector<Particle>& particles, Mean start, double radius_m, double radius_rad) {
  for (int i = 0; i < 2; ++i) {
    const Mean next =
        weighted_mean(particles, start.pose.theta_rad, within(start.pose, radius_m, radius_rad));
    if (next.weight <= 0.0) break;
    start = next;
  }
  return start;
}

PoseEstimate estimate_of(const std::vector<Particle>& particles, const Mean& m, double radius_m,
                         double radius_rad) {
  PoseEstimate out;
  out.pose = m.pose;
  out.cluster_weight = m.weight;
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  const auto inside = within(m.pose, radius_m, radius_rad);
  for (const Particle& p : particles) {
    if (!inside(p.pose)) continue;
    const Eigen::Vector3d e(p.pose.x_m - m.pose.x_m, p.pose.y_m - m.pose.y_m,
                            field::wrap_angle_rad(p.pose.theta_rad - m.pose.theta_rad));
    c += p.weight * e * e.transpose();
  }
  if (m.weight > 0.0) out.covariance = c / m.weight;
  return out;
}

}  // namespace

PoseEstimate main_cluster_estimate(const std::vector<Particle>& particles, double radius_m,
                                   double radius_rad) {
  if (particles.empty()) return {};
  const Mean m =
      recentred(particles, heaviest_cell_mean(particles, radius_m, radius_rad), radius_m, radius_rad);
  return estimate_of(particles, m, radius_m, radius_rad);
}

PoseEstimate tracked_cluster_estimate(const std::vector<Particle>& particles, double radius_m,
                                      double radius_rad, const field::FieldPose& previous,
                                      double switch_ratio) {
  if (particles.empty()) return {};
  const Mean main =
      recentred(particles, heaviest_cell_mean(particles, radius_m, radius_rad), radius_m, radius_rad);
  const Mean near_previous =
      weighted_mean(particles, previous.theta_rad, within(previous, radius_m, radius_rad));
  if (near_previous.weight <= 0.0) return estimate_of(particles, main, radius_m, radius_rad);
  const Mean track = recentred(particles, near_previous, radius_m, radius_rad);
  return estimate_of(particles, main.weight <= switch_ratio * track.weight ? track : main, radius_m,
                     radius_rad);
}

}  // namespace naoloop::amcl
