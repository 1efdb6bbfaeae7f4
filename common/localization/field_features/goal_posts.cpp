#include "localization/field_features/goal_posts.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace naoloop::field_features {
namespace {

constexpr int kColumnStepPx = 2;
constexpr int kFootRowsPx = 6;  // a foot column ends this near the lowest one

struct Column {
  int u, top, bottom;  // the longest white run, rows top..bottom
};

std::optional<Column> longest_run(const cv::Mat& classes, int u) {
  int best_top = -1, best_bottom = -1, start = -1;
  for (int v = 0; v <= classes.rows; ++v) {
    const bool white = v < classes.rows && classes.at<std::uint8_t>(v, u) == kWhite;
    if (white && start < 0) start = v;
    if (!white && start >= 0) {
      if (v - 1 - start > best_bottom - best_top) best_top = start, best_bottom = v - 1;
      start = -1;
    }
  }
  if (best_top < 0) return std::nullopt;
  return Column{u, best_top, best_bottom};
}

// A column standing up from green ground high enough to be a post.
bool stands_up(const cv::Mat& classes, const percepts::GroundCamera& cam, const Column& c,
               const BlobSettings& s) {
  if (c.bottom >= classes.rows - 2) return false;
  bool green_below = false;
  for (int v = c.bottom + 1; v < std::min(classes.rows, c.bottom + 5); ++v) {
    green_below = green_below || classes.at<std::uint8_t>(v, c.u) == kGreen;
  }
  if (!green_below) return false;
  const std::optional<Eigen::Vector2d> foot = cam.ground_of_pixel(Eigen::Vector2d(c.u, c.bottom + 0.5));
  if (!foot) return false;
  if (c.top == 0) return true;
  const std::optional<Eigen::Vector3d> ray = cam.ray_of_pixel(Eigen::Vector2d(c.u, c.top - 0.5));
  if (!ray) return false;
  const Eigen::Vector3d centre = cam.centre_m();
  const Eigen::Vector2d r2 = ray->head<2>();
  if (r2.squaredNorm() < 1e-12) return false;
  const double t = (*foot - centre.head<2>()).dot(r2) / r2.squaredNorm();
  return t > 0.0 && centre.z() + t * ray->z() >= s.post_min_visible_height_m;
}

std::optional<GroundBlob> post_of(const std::vector<Column>& group, const percepts::GroundCamera& cam,
                                  const BlobSettings& s) {
  // The foot: the columns reaching down to the lowest bottom (a post seen off the image centre leans,
  // its outer columns end on its edge higher up). Most columns of an upright post do; of a slanted
  // line, few.
  int lowest = 0, top = group.front().top;
  for (const Column& c : group) lowest = std::max(lowest, c.bottom), top = std::min(top, c.top);
  std::vector<Column> foot;
  for (const Column& c : group) {
    if (lowest - c.bottom <= kFootRowsPx) foot.push_back(c);
  }
  if (foot.size() < 2 || 2 * foot.size() < group.size()) return std::nullopt;
  const double bottom = lowest + 0.5;
  const double left = foot.front().u - 0.5 * kColumnStepPx, right = foot.back().u + 0.5 * kColumnStepPx;
  const std::optional<Eigen::Vector2d> gl = cam.ground_of_pixel(Eigen::Vector2d(left, bottom));
  const std::optional<Eigen::Vector2d> gr = cam.ground_of_pixel(Eigen::Vector2d(right, bottom));
  if (!gl || !gr) return std::nullopt;
  const double width = (*gl - *gr).norm();
  if (width < s.post_min_width_m || width > s.post_max_width_m) return std::nullopt;
  // Up the run the post keeps its width: most foot columns still white 60 % of the way up.
  const double mid = bottom - 0.6 * (bottom - top);
  const auto covering =
      std::count_if(foot.begin(), foot.end(), [mid](const Column& c) { return c.top <= mid; });
  if (covering < 0.6 * static_cast<double>(foot.size())) return std::nullopt;
  // Half way up, no wider than a post either (a robot's round foot reaches the lowest row only in
  // its middle columns): the columns white there, at the foot's metres per pixel.
  const double half = bottom - 0.5 * (bottom - top);
  const auto across = std::count_if(group.begin(), group.end(),
                                    [half](const Column& c) { return c.top <= half && c.bottom >= half; });
  const double metres_per_px = width / (right - left);
  if (static_cast<double>(across * kColumnStepPx) * metres_per_px > s.post_max_width_m) return std::nullopt;
  const Eigen::Vector2d foot_uv(0.5 * (foot.front().u + foot.back().u), bottom);
  const std::optional<Eigen::Vector2d> foot_m = cam.ground_of_pixel(foot_uv);
  if (!foot_m) return std::nullopt;
  const Eigen::Vector2d away = (*foot_m - cam.centre_m().head<2>()).normalized();
  const Eigen::Vector2d centre = *foot_m + s.post_radius_m * away;
  const std::optional<Eigen::Vector2d> uv = cam.pixel_of_ground(centre);
  return GroundBlob{uv ? *uv : foot_uv, centre, 0.0};
}

}  // namespace

std::vector<GroundBlob> find_posts(const ColourImage& colours, const percepts::GroundCamera& camera,
                                   const BlobSettings& s) {
  std::vector<GroundBlob> posts;
  std::vector<Column> group;
  const auto close_group = [&] {
    if (group.size() >= 2) {
      if (const auto p = post_of(group, camera, s)) posts.push_back(*p);
    }
    group.clear();
  };
  for (int u = 0; u < colours.classes.cols; u += kColumnStepPx) {
    const std::optional<Column> c = longest_run(colours.classes, u);
    if (!c || !stands_up(colours.classes, camera, *c, s)) {
      close_group();
      continue;
    }
    group.push_back(*c);
  }
  close_group();
  return posts;
}

}  // namespace naoloop::field_features
