#include "localization/field_features/ball.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace naoloop::field_features {
namespace {

constexpr int kCentreSteps = 3;

struct Disc {
  Eigen::Vector2d centre_px;
  double radius_px;
  Eigen::Vector3d ball_m;  // the ball's centre, robot frame
};

// The ball's image radius were its centre's image at `uv`; empty above the horizon.
std::optional<Disc> disc_at(const percepts::GroundCamera& cam, const Eigen::Vector2d& uv, double radius_m) {
  const std::optional<Eigen::Vector3d> ray = cam.ray_of_pixel(uv);
  const Eigen::Vector3d c = cam.centre_m();
  if (!ray || !(ray->z() < 0.0) || c.z() <= radius_m) return std::nullopt;
  const Eigen::Vector3d ball = c + ((radius_m - c.z()) / ray->z()) * *ray;
  return Disc{uv, cam.intrinsics.fx_px * radius_m / (ball - c).norm(), ball};
}

struct Counts {
  int ball = 0, dark = 0, white = 0, green = 0, all = 0;
  Eigen::Vector2d ball_sum = Eigen::Vector2d::Zero();
};

// The classes of the pixels at distances [r0, r1) from the centre.
Counts count_ring(const cv::Mat& classes, const Eigen::Vector2d& c, double r0, double r1) {
  Counts n;
  const int u0 = std::max(0, static_cast<int>(c.x() - r1)),
            u1 = std::min(classes.cols - 1, static_cast<int>(c.x() + r1));
  const int v0 = std::max(0, static_cast<int>(c.y() - r1)),
            v1 = std::min(classes.rows - 1, static_cast<int>(c.y() + r1));
  for (int v = v0; v <= v1; ++v) {
    const auto* row = classes.ptr<std::uint8_t>(v);
    for (int u = u0; u <= u1; ++u) {
      const double d2 = (u - c.x()) * (u - c.x()) + (v - c.y()) * (v - c.y());
      if (d2 < r0 * r0 || d2 >= r1 * r1) continue;
      ++n.all;
      n.dark += row[u] == kDark;
      n.white += row[u] == kWhite;
      n.green += row[u] == kGreen;
      if (row[u] == kDark || row[u] == kWhite) ++n.ball, n.ball_sum += Eigen::Vector2d(u, v);
    }
  }
  return n;
}

// The middle of the non-green run through `c` along (du, dv), at most `reach` either side (gaps of
// up to 2 px bridged: a patch's blurred rim).
double run_middle(const cv::Mat& classes, const Eigen::Vector2d& c, int du, int dv, double reach) {
  const auto extent = [&](int sign) {
    int last = 0, gap = 0;
    for (int k = 1; k <= static_cast<int>(reach) && gap <= 2; ++k) {
      const int u = static_cast<int>(std::lround(c.x())) + sign * k * du;
      const int v = static_cast<int>(std::lround(c.y())) + sign * k * dv;
      if (u < 0 || v < 0 || u >= classes.cols || v >= classes.rows) break;
      if (classes.at<std::uint8_t>(v, u) == kGreen) {
        ++gap;
      } else {
        last = k, gap = 0;
      }
    }
    return last;
  };
  return 0.5 * (extent(1) - extent(-1));
}

std::optional<Disc> ball_from_seed(const ColourImage& col, const percepts::GroundCamera& cam,
                                   const Eigen::Vector2d& seed, const BlobSettings& s) {
  std::optional<Disc> d = disc_at(cam, seed, s.ball_radius_m);
  for (int k = 0; d && k < kCentreSteps; ++k) {
    const Counts n = count_ring(col.classes, d->centre_px, 0.0, d->radius_px);
    if (n.ball == 0) return std::nullopt;
    d = disc_at(cam, n.ball_sum / n.ball, s.ball_radius_m);
  }
  // Then to the middle of its row's and column's extent (the mean leans towards lit white).
  for (int k = 0; d && k < 2; ++k) {
    const Eigen::Vector2d c = d->centre_px;
    const double reach = 1.4 * d->radius_px;
    d = disc_at(
        cam,
        c + Eigen::Vector2d(run_middle(col.classes, c, 1, 0, reach), run_middle(col.classes, c, 0, 1, reach)),
        s.ball_radius_m);
  }
  if (!d || d->radius_px < 2.0) return std::nullopt;
  const Counts in = count_ring(col.classes, d->centre_px, 0.0, d->radius_px);
  const Counts ring = count_ring(col.classes, d->centre_px, 1.2 * d->radius_px, 1.7 * d->radius_px);
  if (in.all == 0 || ring.all == 0) return std::nullopt;
  const double all = in.all;
  if (all - in.green < s.ball_min_cover * all || in.dark < s.ball_min_dark_share * all ||
      in.white < s.ball_min_white_share * all || ring.green < s.ball_min_ring_green * ring.all) {
    return std::nullopt;
  }
  return d;
}

}  // namespace

std::vector<GroundBlob> find_balls(const ColourImage& colours, const percepts::GroundCamera& camera,
                                   int first_row, const BlobSettings& s) {
  cv::Mat dark = colours.classes == kDark;
  dark.rowRange(0, std::clamp(first_row, 0, dark.rows)).setTo(0);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
  std::vector<GroundBlob> balls;
  for (int k = 1; k < n; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < 2) continue;
    const Eigen::Vector2d seed(centroids.at<double>(k, 0), centroids.at<double>(k, 1));
    const std::optional<Disc> d = ball_from_seed(colours, camera, seed, s);
    if (!d) continue;
    const bool known = std::any_of(balls.begin(), balls.end(), [&](const GroundBlob& b) {
      return (b.radius_px > 0.0) && (b.uv_px - d->centre_px).norm() < b.radius_px;
    });
    if (known) continue;
    // uv_px: the centre's image while deduplicating; the ground point's pixel once all are known.
    balls.push_back({d->centre_px, d->ball_m.head<2>(), d->radius_px});
  }
  for (GroundBlob& b : balls) {
    if (const auto uv = camera.pixel_of_ground(b.ground_m)) b.uv_px = *uv;
  }
  return balls;
}

}  // namespace naoloop::field_features
