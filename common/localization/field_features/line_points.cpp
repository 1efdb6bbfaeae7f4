#include "localization/field_features/line_points.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace naoloop::field_features {
namespace {

struct Scan {
  const ColourImage& colours;
  const percepts::GroundCamera& camera;
  const LinePointSettings& s;
  std::vector<LinePoint>* out;

  std::uint8_t cls(int u, int v) const { return colours.classes.at<std::uint8_t>(v, u); }
  bool inside(int u, int v) const {
    return u >= 1 && v >= 1 && u < colours.luma.cols - 1 && v < colours.luma.rows - 1;
  }

  Eigen::Vector2d gradient(int u, int v) const {
    const cv::Mat& y = colours.luma;
    const auto at = [&](int du, int dv) { return static_cast<double>(y.at<std::uint8_t>(v + dv, u + du)); };
    const double gx = (at(1, -1) + 2 * at(1, 0) + at(1, 1)) - (at(-1, -1) + 2 * at(-1, 0) + at(-1, 1));
    const double gy = (at(-1, 1) + 2 * at(0, 1) + at(1, 1)) - (at(-1, -1) + 2 * at(0, -1) + at(1, -1));
    return {gx, gy};
  }

  // Green within green_gap_px from (u, v) stepping by (du, dv).
  bool green_near(int u, int v, int du, int dv) const {
    for (int k = 0; k < s.green_gap_px; ++k, u += du, v += dv) {
      if (!inside(u, v)) return false;
      if (cls(u, v) == kGreen) return true;
    }
    return false;
  }

  // The run from a to b (pixels (u, v) = start + t (du, dv), t in [a, b]) as a line point.
  void take_run(const Eigen::Vector2i& start, const Eigen::Vector2i& step, int a, int b) const {
    const Eigen::Vector2i pa = start + a * step, pb = start + b * step;
    if (!inside(pa.x(), pa.y()) || !inside(pb.x(), pb.y())) return;
    if (!green_near(pa.x() - step.x(), pa.y() - step.y(), -step.x(), -step.y())) return;
    if (!green_near(pb.x() + step.x(), pb.y() + step.y(), step.x(), step.y())) return;
    const Eigen::Vector2d c = 0.5 * (pa + pb).cast<double>();
    const std::optional<Eigen::Vector2d> g0 = camera.ground_of_pixel(c);
    const std::optional<Eigen::Vector2d> g1 = camera.ground_of_pixel(c + step.cast<double>());
    if (!g0 || !g1) return;
    const double range = g0->norm();
    if (range > s.max_range_m) return;
    const double expected_px = 0.05 / std::max(1e-6, (*g1 - *g0).norm());
    const double width = b - a + 1;
    if (width < s.min_width_ratio * expected_px - s.slack_px ||
        width > s.max_width_ratio * expected_px + s.slack_px)
      return;
    const Eigen::Vector2d normal = gradient(pa.x(), pa.y()) - gradient(pb.x(), pb.y());
    if (normal.norm() < 1e-6) return;
    const Eigen::Vector2d tangent = Eigen::Vector2d(-normal.y(), normal.x()).normalized();
    const std::optional<Eigen::Vector2d> ga = camera.ground_of_pixel(c - 2.0 * tangent);
    const std::optional<Eigen::Vector2d> gb = camera.ground_of_pixel(c + 2.0 * tangent);
    if (!ga || !gb || (*gb - *ga).norm() < 1e-9) return;
    out->push_back({c, *g0, (*gb - *ga).normalized(), range});
  }

  // Every white run along start + t step, t in [0, n).
  void scan(const Eigen::Vector2i& start, const Eigen::Vector2i& step, int n) const {
    int run_start = -1;
    for (int t = 0; t <= n; ++t) {
      const Eigen::Vector2i p = start + t * step;
      const bool white = t < n && colours.luma.at<std::uint8_t>(p.y(), p.x()) >= colours.line_threshold &&
                         cls(p.x(), p.y()) != kGreen;
      if (white && run_start < 0) run_start = t;
      if (!white && run_start >= 0) {
        take_run(start, step, run_start, t - 1);
        run_start = -1;
      }
    }
  }
};

}  // namespace

int first_ground_row(const percepts::GroundCamera& camera, double max_range_m) {
  const int w = camera.intrinsics.width_px, h = camera.intrinsics.height_px;
  for (int v = 0; v < h; v += 4) {
    for (const int u : {0, w / 2, w - 1}) {
      const std::optional<Eigen::Vector2d> g = camera.ground_of_pixel(Eigen::Vector2d(u, v));
      if (g && g->norm() <= max_range_m) return std::max(0, v - 4);
    }
  }
  return h;
}

std::vector<LinePoint> find_line_points(const ColourImage& colours, const percepts::GroundCamera& camera,
                                        int first_row, const LinePointSettings& s) {
  std::vector<LinePoint> out;
  const Scan scan{colours, camera, s, &out};
  const int w = colours.classes.cols, h = colours.classes.rows;
  first_row = std::clamp(first_row, 0, h);
  for (int u = s.scan_step_px / 2; u < w; u += s.scan_step_px) {
    scan.scan({u, first_row}, {0, 1}, h - first_row);
  }
  for (int v = first_row + s.scan_step_px / 2; v < h; v += s.scan_step_px) scan.scan({0, v}, {1, 0}, w);
  return out;
}

}  // namespace naoloop::field_features
