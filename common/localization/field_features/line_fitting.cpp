#include "localization/field_features/line_fitting.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace naoloop::field_features {
namespace {

constexpr double kPi = 3.14159265358979323846;

double tolerance(const LinePoint& p, const LineFitSettings& s) {
  return s.inlier_base_m + s.inlier_per_m2 * p.range_m * p.range_m;
}

Eigen::Vector2d normal_of(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

// How many pool points the line through p0 along d has (line_inliers without the list).
int count_line_inliers(const std::vector<LinePoint>& pts, const std::vector<bool>& used,
                       const std::vector<double>& tol, const Eigen::Vector2d& p0, const Eigen::Vector2d& d,
                       double min_dot) {
  const Eigen::Vector2d n = normal_of(d);
  int count = 0;
  for (std::size_t j = 0; j < pts.size(); ++j) {
    if (used[j]) continue;
    const LinePoint& q = pts[j];
    count += std::abs(q.direction.dot(d)) >= min_dot && std::abs(n.dot(q.ground_m - p0)) <= tol[j];
  }
  return count;
}

int count_circle_inliers(const std::vector<LinePoint>& pts, const std::vector<bool>& used,
                         const std::vector<double>& tol, const Eigen::Vector2d& c, double r, double max_dot) {
  int count = 0;
  for (std::size_t j = 0; j < pts.size(); ++j) {
    if (used[j]) continue;
    const Eigen::Vector2d rel = pts[j].ground_m - c;
    const double d2 = rel.squaredNorm();
    if (d2 < (r - tol[j]) * (r - tol[j]) || d2 > (r + tol[j]) * (r + tol[j])) continue;
    count += std::abs(pts[j].direction.dot(rel)) <= max_dot * std::sqrt(d2);
  }
  return count;
}

std::vector<double> tolerances(const std::vector<LinePoint>& pts, const LineFitSettings& s) {
  std::vector<double> tol;
  for (const LinePoint& p : pts) tol.push_back(tolerance(p, s));
  return tol;
}

// Inliers of the circle of radius r about c among the points still in the pool.
std::vector<int> circle_inliers(const std::vector<LinePoint>& pts, const std::vector<bool>& used,
                                const Eigen::Vector2d& c, double r, const LineFitSettings& s) {
  const double max_dot = std::sin(s.max_angle_rad);
  std::vector<int> in;
  for (int j = 0; j < static_cast<int>(pts.size()); ++j) {
    if (used[static_cast<std::size_t>(j)]) continue;
    const Eigen::Vector2d rel = pts[static_cast<std::size_t>(j)].ground_m - c;
    const double d = rel.norm();
    if (std::abs(d - r) > tolerance(pts[static_cast<std::size_t>(j)], s) || d < 1e-9) continue;
    if (std::abs(pts[static_cast<std::size_t>(j)].direction.dot(rel / d)) > max_dot) continue;
    in.push_back(j);
  }
  return in;
}

Eigen::Vector2d refine_centre(const std::vector<LinePoint>& pts, const std::vector<int>& in,
                              Eigen::Vector2d c, double r) {
  for (int iteration = 0; iteration < 5; ++iteration) {
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
    for (const int j : in) {
      const Eigen::Vector2d rel = pts[static_cast<std::size_t>(j)].ground_m - c;
      const double d = rel.norm();
      if (d < 1e-9) continue;
      const Eigen::Vector2d jac = -rel / d;  // d(|p - c| - r)/dc
      jtj += jac * jac.transpose();
      jtr += jac * (d - r);
    }
    if (std::abs(jtj.determinant()) < 1e-12) break;
    c -= jtj.ldlt().solve(jtr);
  }
  return c;
}

// The longest arc the points cover without a gap above max_gap_rad.
double arc_span(const std::vector<LinePoint>& pts, const std::vector<int>& in, const Eigen::Vector2d& c,
                double max_gap_rad) {
  std::vector<double> a;
  for (const int j : in) {
    const Eigen::Vector2d rel = pts[static_cast<std::size_t>(j)].ground_m - c;
    a.push_back(std::atan2(rel.y(), rel.x()));
  }
  if (a.size() < 2) return 0.0;
  std::sort(a.begin(), a.end());
  const std::size_t n = a.size();
  for (std::size_t k = 0; k < n; ++k) a.push_back(a[k] + 2 * kPi);  // once round again
  double best = 0.0;
  std::size_t start = 0;
  for (std::size_t k = 1; k < a.size(); ++k) {
    if (a[k] - a[k - 1] > max_gap_rad || k - start >= n) start = k;
    best = std::max(best, a[k] - a[start]);
  }
  return std::min(best, 2 * kPi);
}

// Mean and unit principal direction of the points; the RMS distance across it.
struct AxisFit {
  Eigen::Vector2d mean, direction;
  double rms_m;
};
AxisFit principal_axis(const std::vector<LinePoint>& pts, const std::vector<int>& in) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const int j : in) mean += pts[static_cast<std::size_t>(j)].ground_m;
  mean /= std::max<std::size_t>(1, in.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const int j : in) {
    const Eigen::Vector2d d = pts[static_cast<std::size_t>(j)].ground_m - mean;
    cov += d * d.transpose();
  }
  cov /= std::max<std::size_t>(1, in.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  return {mean, eig.eigenvectors().col(1), std::sqrt(std::max(0.0, eig.eigenvalues()(0)))};
}

std::optional<GroundCircle> find_circle(const std::vector<LinePoint>& pts, double r, const LineFitSettings& s,
                                        std::vector<bool>* used) {
  const std::vector<double> tol = tolerances(pts, s);
  int best_count = 0;
  Eigen::Vector2d best_c = Eigen::Vector2d::Zero();
  for (const LinePoint& p : pts) {
    for (const double side : {-1.0, 1.0}) {
      const Eigen::Vector2d c = p.ground_m + side * r * normal_of(p.direction);
      const int count = count_circle_inliers(pts, *used, tol, c, r, std::sin(s.max_angle_rad));
      if (count > best_count) best_count = count, best_c = c;
    }
  }
  if (best_count < s.circle_min_points) return std::nullopt;
  const std::vector<int> best = circle_inliers(pts, *used, best_c, r, s);
  const Eigen::Vector2d c = refine_centre(pts, best, best_c, r);
  const std::vector<int> in = circle_inliers(pts, *used, c, r, s);
  const double span = arc_span(pts, in, c, s.circle_max_gap_rad);
  if (static_cast<int>(in.size()) < s.circle_min_points || span < s.circle_min_span_rad) return std::nullopt;
  if (principal_axis(pts, in).rms_m < s.circle_line_rms_m) return std::nullopt;
  for (const int j : in) (*used)[static_cast<std::size_t>(j)] = true;
  return GroundCircle{c, static_cast<int>(in.size()), span};
}

std::vector<int> line_inliers(const std::vector<LinePoint>& pts, const std::vector<bool>& used,
                              const Eigen::Vector2d& p0, const Eigen::Vector2d& d, const LineFitSettings& s) {
  const double min_dot = std::cos(s.max_angle_rad);
  const Eigen::Vector2d n = normal_of(d);
  std::vector<int> in;
  for (int j = 0; j < static_cast<int>(pts.size()); ++j) {
    const LinePoint& q = pts[static_cast<std::size_t>(j)];
    if (used[static_cast<std::size_t>(j)]) continue;
    if (std::abs(n.dot(q.ground_m - p0)) > tolerance(q, s) || std::abs(q.direction.dot(d)) < min_dot)
      continue;
    in.push_back(j);
  }
  return in;
}

struct Openness {
  const percepts::GroundCamera& camera;
  const cv::Mat& classes;
  double margin_px, max_range_m;

  bool white_near(const Eigen::Vector2d& ground_m) const {
    const std::optional<Eigen::Vector2d> uv = camera.pixel_of_ground(ground_m);
    if (!uv) return false;
    const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int x = u + du, y = v + dv;
        if (x >= 0 && y >= 0 && x < classes.cols && y < classes.rows &&
            classes.at<std::uint8_t>(y, x) == kWhite)
          return true;
      }
    }
    return false;
  }
  // The line may go on beyond `end` (outward direction `out`): out of the image, out of range, or
  // still white beyond it (points the scanlines did not take).
  bool open(const Eigen::Vector2d& end, const Eigen::Vector2d& out) const {
    const Eigen::Vector2d beyond = end + 0.15 * out;
    if (beyond.norm() > max_range_m) return true;
    const std::optional<Eigen::Vector2d> uv = camera.pixel_of_ground(beyond);
    if (!uv || !camera.intrinsics.inside_image(*uv, margin_px)) return true;
    int white = 0;
    for (const double d_m : {0.12, 0.22, 0.32}) white += white_near(end + d_m * out);
    return white >= 2;
  }
};

// The line's inliers split at gaps into segments.
void split_into_segments(const std::vector<LinePoint>& pts, const std::vector<int>& in, const AxisFit& axis,
                         const Openness& openness, const LineFitSettings& s,
                         std::vector<GroundSegment>* out) {
  std::vector<double> t;
  for (const int j : in)
    t.push_back(axis.direction.dot(pts[static_cast<std::size_t>(j)].ground_m - axis.mean));
  std::sort(t.begin(), t.end());
  std::size_t first = 0;
  for (std::size_t k = 1; k <= t.size(); ++k) {
    if (k < t.size() && t[k] - t[k - 1] <= s.max_gap_m) continue;
    const int n = static_cast<int>(k - first);
    if (n >= s.min_points && t[k - 1] - t[first] >= s.min_length_m) {
      GroundSegment g;
      g.start_m = axis.mean + t[first] * axis.direction;
      g.end_m = axis.mean + t[k - 1] * axis.direction;
      g.points = n;
      g.start_open = openness.open(g.start_m, -axis.direction);
      g.end_open = openness.open(g.end_m, axis.direction);
      out->push_back(g);
    }
    first = k;
  }
}

}  // namespace

FieldLines fit_field_lines(const std::vector<LinePoint>& pts, double circle_radius_m,
                           const percepts::GroundCamera& camera, const cv::Mat& classes,
                           double open_margin_px, double max_range_m, const LineFitSettings& s) {
  FieldLines lines;
  std::vector<bool> used(pts.size(), false);
  lines.circle = find_circle(pts, circle_radius_m, s, &used);
  const Openness openness{camera, classes, open_margin_px, max_range_m};
  const std::vector<double> tol = tolerances(pts, s);
  const double min_dot = std::cos(s.max_angle_rad);
  while (static_cast<int>(lines.segments.size()) < s.max_segments) {
    int best_count = 0;
    std::size_t best_seed = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (used[i]) continue;
      const int count = count_line_inliers(pts, used, tol, pts[i].ground_m, pts[i].direction, min_dot);
      if (count > best_count) best_count = count, best_seed = i;
    }
    if (best_count < s.min_points) break;
    const std::vector<int> best =
        line_inliers(pts, used, pts[best_seed].ground_m, pts[best_seed].direction, s);
    const AxisFit axis = principal_axis(pts, best);
    std::vector<int> in = line_inliers(pts, used, axis.mean, axis.direction, s);
    if (in.size() < best.size()) in = best;
    split_into_segments(pts, in, principal_axis(pts, in), openness, s, &lines.segments);
    for (const int j : in) used[static_cast<std::size_t>(j)] = true;
  }
  return lines;
}

}  // namespace naoloop::field_features
