#include "localization/field_features/blobs.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "localization/field_features/ball.h"
#include "localization/field_features/goal_posts.h"

namespace naoloop::field_features {
namespace {

struct Region {
  cv::Rect box;
  int area;
  Eigen::Vector2d centroid;
};

double share_of(const cv::Mat& classes, const cv::Rect& box, ColourClass c) {
  const cv::Rect r = box & cv::Rect(0, 0, classes.cols, classes.rows);
  if (r.area() == 0) return 0.0;
  return static_cast<double>(cv::countNonZero(classes(r) == c)) / r.area();
}

double ground_distance(const percepts::GroundCamera& cam, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const std::optional<Eigen::Vector2d> ga = cam.ground_of_pixel(a), gb = cam.ground_of_pixel(b);
  return ga && gb ? (*ga - *gb).norm() : -1.0;
}

std::optional<GroundBlob> penalty_mark(const ColourImage& col, const percepts::GroundCamera& cam,
                                       const Region& r, const BlobSettings& s) {
  const cv::Rect& b = r.box;
  if (b.x <= 1 || b.y <= 1 || b.br().x >= col.classes.cols - 1 || b.br().y >= col.classes.rows - 1)
    return std::nullopt;
  if (share_of(col.classes, b, kDark) > 0.0) return std::nullopt;
  const double cy = b.y + 0.5 * (b.height - 1), cx = b.x + 0.5 * (b.width - 1);
  const double across = ground_distance(cam, {b.x - 0.5, cy}, {b.br().x - 0.5, cy});
  const double along = ground_distance(cam, {cx, b.y - 0.5}, {cx, b.br().y - 0.5});
  if (across < s.mark_min_m || across > s.mark_max_m || along < s.mark_min_m * 0.8 || along > s.mark_max_m)
    return std::nullopt;
  const int gx = std::max(3, b.width), gy = std::max(3, b.height);
  const cv::Rect ring(b.x - gx, b.y - gy, b.width + 2 * gx, b.height + 2 * gy);
  const double ring_area = ring.area() - b.area();
  const double green = share_of(col.classes, ring, kGreen) * ring.area() / ring_area;
  if (green < 0.75) return std::nullopt;
  // Nothing bright on its row for twice its width either side (a broken line's next dash).
  const int row = static_cast<int>(std::lround(r.centroid.y()));
  const auto* luma = col.luma.ptr<std::uint8_t>(row);
  for (int u = std::max(0, b.x - 2 * b.width); u < std::min(col.luma.cols, b.br().x + 2 * b.width); ++u) {
    if ((u < b.x - 1 || u > b.br().x) && luma[u] >= col.line_threshold) return std::nullopt;
  }
  const std::optional<Eigen::Vector2d> g = cam.ground_of_pixel(r.centroid);
  if (!g || g->norm() > s.mark_max_range_m) return std::nullopt;
  return GroundBlob{r.centroid, *g, 0.0};
}

std::vector<Region> regions_below(const cv::Mat& classes, int first_row, int min_pixels) {
  cv::Mat mask = (classes == kWhite) | (classes == kDark);
  mask.rowRange(0, std::clamp(first_row, 0, mask.rows)).setTo(0);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<Region> out;
  for (int k = 1; k < n; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area < min_pixels) continue;
    out.push_back({cv::Rect(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                            stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT)),
                   area, Eigen::Vector2d(centroids.at<double>(k, 0), centroids.at<double>(k, 1))});
  }
  return out;
}

}  // namespace

Blobs find_blobs(const ColourImage& colours, const percepts::GroundCamera& camera, int first_row,
                 const BlobSettings& s) {
  Blobs out;
  for (const Region& r : regions_below(colours.classes, first_row, s.min_pixels)) {
    if (const auto mark = penalty_mark(colours, camera, r, s)) out.penalty_marks.push_back(*mark);
  }
  out.balls = find_balls(colours, camera, first_row, s);
  out.posts = find_posts(colours, camera, s);
  return out;
}

}  // namespace naoloop::field_features
