#include "calibration/vision/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"
#include "platform/util/config_dir.h"

namespace naoloop::vision {

namespace {

using util::kPi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A small convex polygon with a fixed capacity (a quadrilateral clipped by at most four half-planes).
struct Poly {
  std::array<cv::Point2d, 16> p;
  int n = 0;
};

// Keeps the part of `in` where nx * x + ny * y + d >= 0.
void clip_halfplane(const Poly& in, double nx, double ny, double d, Poly* out) {
  out->n = 0;
  if (in.n == 0) return;
  for (int i = 0; i < in.n; ++i) {
    const cv::Point2d& a = in.p[static_cast<std::size_t>(i)];
    const cv::Point2d& b = in.p[static_cast<std::size_t>((i + 1) % in.n)];
    const double sa = nx * a.x + ny * a.y + d;
    const double sb = nx * b.x + ny * b.y + d;
    if (sa >= 0.0 && out->n < 16) out->p[static_cast<std::size_t>(out->n++)] = a;
    if ((sa >= 0.0) != (sb >= 0.0) && out->n < 16) {
      const double t = sa / (sa - sb);
      out->p[static_cast<std::size_t>(out->n++)] = a + t * (b - a);
    }
  }
}

double poly_area(const Poly& q) {
  double s = 0.0;
  for (int i = 0; i < q.n; ++i) {
    const cv::Point2d& a = q.p[static_cast<std::size_t>(i)];
    const cv::Point2d& b = q.p[static_cast<std::size_t>((i + 1) % q.n)];
    s += a.x * b.y - a.y * b.x;
  }
  return 0.5 * std::abs(s);
}

// Area of q inside the axis-aligned box [a0, a1] x [b0, b1].
double area_in_box(const Poly& q, double a0, double a1, double b0, double b1) {
  Poly t1, t2;
  clip_halfplane(q, 1.0, 0.0, -a0, &t1);
  clip_halfplane(t1, -1.0, 0.0, a1, &t2);
  clip_halfplane(t2, 0.0, 1.0, -b0, &t1);
  clip_halfplane(t1, 0.0, -1.0, b1, &t2);
  return poly_area(t2);
}

// A convex polygon as inward half-planes (unit normals), for coverage tests.
struct ConvexRegion {
  std::vector<cv::Vec3d> planes;  // nx, ny, d: inside where nx * x + ny * y + d >= 0
  cv::Rect bbox;
};

ConvexRegion make_region(const std::vector<cv::Point2d>& poly_in, int w, int h) {
  std::vector<cv::Point2f> pts(poly_in.begin(), poly_in.end()), hull;
  ConvexRegion r;
  if (pts.size() < 3) return r;
  cv::convexHull(pts, hull, /*clockwise=*/false);
  if (hull.size() < 3) return r;
  double signed_area = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    signed_area += static_cast<double>(a.x) * b.y - static_cast<double>(a.y) * b.x;
  }
  const double orient = signed_area > 0.0 ? 1.0 : -1.0;
  double minx = 1e18, miny = 1e18, maxx = -1e18, maxy = -1e18;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const cv::Point2d a = hull[i];
    const cv::Point2d b = hull[(i + 1) % hull.size()];
    const cv::Point2d e = b - a;
    const double len = std::hypot(e.x, e.y);
    if (len < 1e-12) continue;
    // Inward normal for counter-clockwise order (in a y-down image, orient handles either winding).
    const double nx = -e.y / len * orient, ny = e.x / len * orient;
    r.planes.emplace_back(nx, ny, -(nx * a.x + ny * a.y));
    minx = std::min(minx, a.x), maxx = std::max(maxx, a.x);
    miny = std::min(miny, a.y), maxy = std::max(maxy, a.y);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(minx)) - 1);
  const int y0 = std::max(0, static_cast<int>(std::floor(miny)) - 1);
  const int x1 = std::min(w - 1, static_cast<int>(std::ceil(maxx)) + 1);
  const int y1 = std::min(h - 1, static_cast<int>(std::ceil(maxy)) + 1);
  r.bbox = (x1 >= x0 && y1 >= y0) ? cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1) : cv::Rect();
  return r;
}

bool region_contains(const ConvexRegion& r, const cv::Point2d& p) {
  if (r.planes.empty()) return false;
  for (const auto& pl : r.planes) {
    if (pl[0] * p.x + pl[1] * p.y + pl[2] < 0.0) return false;
  }
  return true;
}

// Fraction of pixel (u, v) covered by the region.
double region_coverage(const ConvexRegion& r, int u, int v) {
  double min_d = 1e18;
  for (const auto& pl : r.planes) min_d = std::min(min_d, pl[0] * u + pl[1] * v + pl[2]);
  if (min_d >= 0.7072) return 1.0;
  if (min_d <= -0.7072) return 0.0;
  Poly a, b;
  a.n = 4;
  a.p[0] = {u - 0.5, v - 0.5};
  a.p[1] = {u + 0.5, v - 0.5};
  a.p[2] = {u + 0.5, v + 0.5};
  a.p[3] = {u - 0.5, v + 0.5};
  for (const auto& pl : r.planes) {
    clip_halfplane(a, pl[0], pl[1], pl[2], &b);
    a = b;
  }
  return poly_area(a);
}

}  // namespace

RenderSettings RenderSettings::ideal() {
  RenderSettings s;
  static_cast<SensorSettings&>(s) = SensorSettings::ideal();
  return s;
}

void RenderSettings::validate() const {
  SensorSettings::validate();
  if (!(carpet_radius_m > 0.0))
    throw std::invalid_argument("render setting 'carpet_radius_m' must be positive");
  if (!(random_occluder_probability >= 0.0 && random_occluder_probability <= 1.0)) {
    throw std::invalid_argument("render setting 'random_occluder_probability' must be in [0, 1]");
  }
}

RenderSettings load_render_settings(const std::string& path) {
  const config::Fields root = config::YamlFile::load(path).root();
  std::vector<std::string> keys = sensor_setting_keys();
  keys.insert(keys.end(), {"random_occluder_probability", "carpet_radius_m", "background_rgb"});
  root.allow_only(keys);
  using config::Range;
  RenderSettings s;
  read_sensor_settings(root, &s);
  s.carpet_radius_m = root.number_or("carpet_radius_m", s.carpet_radius_m, Range::positive(1000.0));
  s.random_occluder_probability =
      root.number_or("random_occluder_probability", s.random_occluder_probability, Range::closed(0.0, 1.0));
  if (root.has("background_rgb")) {
    const std::vector<double> c = root.numbers("background_rgb", 3, 3, Range::closed(0.0, 255.0));
    s.background = {c[0], c[1], c[2]};
  }
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw util::InputError(path, "", e.what());
  }
  return s;
}

std::string default_render_settings_path() { return util::config_path("vision/render.yaml"); }

bool RenderedFrame::all_corners_visible() const {
  return !corner_visible.empty() &&
         std::all_of(corner_visible.begin(), corner_visible.end(), [](bool v) { return v; });
}

int RenderedFrame::visible_count() const {
  return static_cast<int>(std::count(corner_visible.begin(), corner_visible.end(), true));
}

BoardRenderer::BoardRenderer(Checkerboard board, CameraIntrinsics camera)
    : board_(std::move(board)), camera_(std::move(camera)) {
  board_.validate();
  camera_.validate();
  const int w = camera_.width_px, h = camera_.height_px;
  grid_rays_.create(h + 1, w + 1, CV_64FC2);
  for (int j = 0; j <= h; ++j) {
    auto* row = grid_rays_.ptr<cv::Vec2d>(j);
    for (int i = 0; i <= w; ++i) {
      cv::Point2d xy;
      if (undistort(camera_, {i - 0.5, j - 0.5}, &xy)) {
        row[i] = {xy.x, xy.y};
      } else {
        row[i] = {kNaN, kNaN};
      }
    }
  }
}

std::vector<cv::Point2d> BoardRenderer::project_corners(const BoardPose& pose) const {
  std::vector<cv::Point2d> out;
  for (const auto& p : inner_corners_m(board_)) {
    const cv::Point3d q = pose.to_camera(p);
    out.push_back(q.z > 1e-9 ? project(camera_, q) : cv::Point2d(kNaN, kNaN));
  }
  return out;
}

namespace {

// Labels of the colour table: the squares (ia * squares_y + ib), then carpet, far ground and sky.
struct Labels {
  int carpet, far, sky;
};

Labels labels_of(const Checkerboard& board) {
  const int n_sq = board.squares_x * board.squares_y;
  return {n_sq, n_sq + 1, n_sq + 2};
}

// Colour table in linear light: squares, then carpet, far ground, sky.
std::vector<cv::Vec3f> colour_table(const Checkerboard& board, const RenderSettings& s, double saturation) {
  const int sx = board.squares_x, sy = board.squares_y;
  const Labels labels = labels_of(board);
  std::vector<cv::Vec3f> colour(static_cast<std::size_t>(sx * sy + 3));
  const cv::Vec3f lin_a = desaturate(to_linear_bgr(board.colour_a, s.gamma), saturation);
  const cv::Vec3f lin_b = desaturate(to_linear_bgr(board.colour_b, s.gamma), saturation);
  for (int ia = 0; ia < sx; ++ia) {
    for (int ib = 0; ib < sy; ++ib)
      colour[static_cast<std::size_t>(ia * sy + ib)] = ((ia + ib) % 2 == 0) ? lin_a : lin_b;
  }
  colour[static_cast<std::size_t>(labels.carpet)] = to_linear_bgr(board.carpet, s.gamma);
  colour[static_cast<std::size_t>(labels.far)] = to_linear_bgr(s.background, s.gamma);
  colour[static_cast<std::size_t>(labels.sky)] = colour[static_cast<std::size_t>(labels.far)];
  return colour;
}

// The pixel-boundary grid on the ground, one row at a time: cell coordinates and labels of where
// each boundary point's ray meets the ground.
struct GroundGrid {
  const cv::Mat& rays;     // (h+1) x (w+1) CV_64FC2, normalised undistorted coordinates
  cv::Matx33d rt;          // optical -> feet rotation
  cv::Point3d cam;         // camera centre in the feet frame
  cv::Point2d c0, cx, cy;  // cell coordinates as an affine function of the feet-frame ground point
  double r2_max;           // carpet radius squared
  int w, sx, sy;
  Labels labels;

  void row(int j, std::vector<cv::Vec2d>& ab, std::vector<int>& lab) const {
    const auto* ray = rays.ptr<cv::Vec2d>(j);
    for (int i = 0; i <= w; ++i) {
      const double x = ray[i][0], y = ray[i][1];
      const double dz = rt(2, 0) * x + rt(2, 1) * y + rt(2, 2);
      if (std::isnan(x) || !(dz < -1e-12)) {
        lab[static_cast<std::size_t>(i)] = labels.sky;
        ab[static_cast<std::size_t>(i)] = {kNaN, kNaN};
        continue;
      }
      const double lam = -cam.z / dz;
      const double px = cam.x + lam * (rt(0, 0) * x + rt(0, 1) * y + rt(0, 2));
      const double py = cam.y + lam * (rt(1, 0) * x + rt(1, 1) * y + rt(1, 2));
      const double a = c0.x + cx.x * px + cy.x * py;
      const double b = c0.y + cx.y * px + cy.y * py;
      ab[static_cast<std::size_t>(i)] = {a, b};
      if (px * px + py * py > r2_max) {
        lab[static_cast<std::size_t>(i)] = labels.far;
      } else if (a >= 0.0 && b >= 0.0 && a < sx && b < sy) {
        lab[static_cast<std::size_t>(i)] = static_cast<int>(a) * sy + static_cast<int>(b);
      } else {
        lab[static_cast<std::size_t>(i)] = labels.carpet;
      }
    }
  }
};

GroundGrid ground_grid(const Checkerboard& board, const cv::Mat& rays, const BoardPose& pose,
                       const RenderSettings& s, int w) {
  const cv::Point2d c0 = feet_to_cell(board, 0.0, 0.0);
  return GroundGrid{rays,
                    pose.rotation().t(),
                    pose.camera_centre_feet(),
                    c0,
                    feet_to_cell(board, 1.0, 0.0) - c0,
                    feet_to_cell(board, 0.0, 1.0) - c0,
                    s.carpet_radius_m * s.carpet_radius_m,
                    w,
                    board.squares_x,
                    board.squares_y,
                    labels_of(board)};
}

// Pixels holding an outer board corner must take the exact path even if their grid points agree.
cv::Mat outer_corner_mask(const Checkerboard& board, const CameraIntrinsics& camera, const BoardPose& pose,
                          int w, int h) {
  const int sx = board.squares_x, sy = board.squares_y;
  cv::Mat force(h, w, CV_8U, cv::Scalar(0));
  const std::array<std::pair<int, int>, 4> outer{{{0, 0}, {0, sy}, {sx, 0}, {sx, sy}}};
  for (const auto& [a, b] : outer) {
    const cv::Point3d q = pose.to_camera(cell_to_feet_m(board, a, b));
    if (q.z <= 1e-9) continue;
    const cv::Point2d p = project(camera, q);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const int u = static_cast<int>(std::lround(p.x)), v = static_cast<int>(std::lround(p.y));
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        if (u + du >= 0 && u + du < w && v + dv >= 0 && v + dv < h) force.at<uchar>(v + dv, u + du) = 1;
      }
    }
  }
  return force;
}

// A pixel whose four corners do not see one label: the exact area integral of the squares over its
// footprint (corners a, b, c, d: top left, top right, bottom right, bottom left), the rest shared
// between carpet and far ground by the corners' labels.
cv::Vec3f boundary_pixel(const std::array<int, 4>& l, const std::array<cv::Vec2d, 4>& ab,
                         const std::vector<cv::Vec3f>& colour, const GroundGrid& grid) {
  const int la = l[0], lb = l[1], lc = l[2], ld = l[3];
  const Labels& labels = grid.labels;
  const int sx = grid.sx, sy = grid.sy;
  const cv::Vec3f mean =
      0.25f * (colour[static_cast<std::size_t>(la)] + colour[static_cast<std::size_t>(lb)] +
               colour[static_cast<std::size_t>(lc)] + colour[static_cast<std::size_t>(ld)]);
  if (la == labels.sky || lb == labels.sky || lc == labels.sky || ld == labels.sky) {
    return mean;  // the horizon: not part of the ground truth
  }
  Poly q;
  q.n = 4;
  for (int k = 0; k < 4; ++k) q.p[static_cast<std::size_t>(k)] = {ab[k][0], ab[k][1]};
  const double area = poly_area(q);
  double amin = q.p[0].x, amax = amin, bmin = q.p[0].y, bmax = bmin;
  for (int k = 1; k < 4; ++k) {
    amin = std::min(amin, q.p[static_cast<std::size_t>(k)].x),
    amax = std::max(amax, q.p[static_cast<std::size_t>(k)].x);
    bmin = std::min(bmin, q.p[static_cast<std::size_t>(k)].y),
    bmax = std::max(bmax, q.p[static_cast<std::size_t>(k)].y);
  }
  const int ia0 = std::max(0, static_cast<int>(std::floor(amin)));
  const int ia1 = std::min(sx - 1, static_cast<int>(std::floor(amax)));
  const int ib0 = std::max(0, static_cast<int>(std::floor(bmin)));
  const int ib1 = std::min(sy - 1, static_cast<int>(std::floor(bmax)));
  if (!(area > 1e-300) || (ia1 - ia0 + 1) * (ib1 - ib0 + 1) > 36) {
    return mean;  // the whole board inside one pixel: far from any use as ground truth
  }
  cv::Vec3d acc(0, 0, 0);
  double covered = 0.0;
  for (int ia = ia0; ia <= ia1; ++ia) {
    for (int ib = ib0; ib <= ib1; ++ib) {
      const double f = area_in_box(q, ia, ia + 1.0, ib, ib + 1.0) / area;
      if (f <= 0.0) continue;
      const cv::Vec3f& c = colour[static_cast<std::size_t>(ia * sy + ib)];
      acc += f * cv::Vec3d(c[0], c[1], c[2]);
      covered += f;
    }
  }
  const double rest = std::max(0.0, 1.0 - covered);
  if (rest > 0.0) {
    int n_far = 0, n_ground = 0;
    for (int lab : {la, lb, lc, ld}) {
      n_far += (lab == labels.far);
      n_ground += (lab == labels.far || lab == labels.carpet);
    }
    const double far_share = n_ground > 0 ? static_cast<double>(n_far) / n_ground : 0.0;
    const cv::Vec3f& cc = colour[static_cast<std::size_t>(labels.carpet)];
    const cv::Vec3f& cf = colour[static_cast<std::size_t>(labels.far)];
    acc += rest *
           ((1.0 - far_share) * cv::Vec3d(cc[0], cc[1], cc[2]) + far_share * cv::Vec3d(cf[0], cf[1], cf[2]));
  }
  return cv::Vec3f(static_cast<float>(acc[0]), static_cast<float>(acc[1]), static_cast<float>(acc[2]));
}

// The scene in linear light, pixel by pixel: one colour where a pixel's four corners agree (and no
// outer board corner is inside), the exact area integral elsewhere.
cv::Mat render_scene(const GroundGrid& grid, const cv::Mat& force, const std::vector<cv::Vec3f>& colour,
                     int h) {
  const int w = grid.w;
  cv::Mat linear(h, w, CV_32FC3);
  std::vector<cv::Vec2d> ab_top(static_cast<std::size_t>(w + 1)), ab_bottom(static_cast<std::size_t>(w + 1));
  std::vector<int> lab_top(static_cast<std::size_t>(w + 1)), lab_bottom(static_cast<std::size_t>(w + 1));
  grid.row(0, ab_top, lab_top);
  for (int v = 0; v < h; ++v) {
    grid.row(v + 1, ab_bottom, lab_bottom);
    const int* l0 = lab_top.data();
    const int* l1 = lab_bottom.data();
    const cv::Vec2d* ab0 = ab_top.data();
    const cv::Vec2d* ab1 = ab_bottom.data();
    const uchar* fr = force.ptr<uchar>(v);
    auto* px = linear.ptr<cv::Vec3f>(v);
    for (int u = 0; u < w; ++u) {
      const int la = l0[u], lb = l0[u + 1], lc = l1[u + 1], ld = l1[u];
      if (la == lb && la == lc && la == ld && !fr[u]) {
        px[u] = colour[static_cast<std::size_t>(la)];
        continue;
      }
      px[u] = boundary_pixel({la, lb, lc, ld}, {ab0[u], ab0[u + 1], ab1[u + 1], ab1[u]}, colour, grid);
    }
    std::swap(ab_top, ab_bottom);
    std::swap(lab_top, lab_bottom);
  }
  return linear;
}

// With probability random_occluder_probability, a random hexagon over one visible corner.
std::optional<Occluder> random_occluder(std::mt19937_64& rng, const RenderSettings& s,
                                        const std::vector<cv::Point2d>& corners_px, const PatternSize& pat,
                                        int w, int h) {
  if (!(s.random_occluder_probability > 0.0 &&
        std::uniform_real_distribution<double>(0.0, 1.0)(rng) < s.random_occluder_probability)) {
    return std::nullopt;
  }
  std::vector<cv::Point2d> inside;
  for (const auto& p : corners_px) {
    if (std::isfinite(p.x) && p.x >= 0 && p.y >= 0 && p.x <= w - 1 && p.y <= h - 1) inside.push_back(p);
  }
  if (inside.empty()) return std::nullopt;
  double spacing = 0.0;
  int n_spacing = 0;
  for (int r = 0; r < pat.rows; ++r) {
    for (int c = 0; c + 1 < pat.cols; ++c) {
      const cv::Point2d d = corners_px[static_cast<std::size_t>(r * pat.cols + c + 1)] -
                            corners_px[static_cast<std::size_t>(r * pat.cols + c)];
      if (std::isfinite(d.x)) spacing += std::hypot(d.x, d.y), ++n_spacing;
    }
  }
  spacing = n_spacing > 0 ? spacing / n_spacing : 0.05 * w;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const cv::Point2d target = inside[static_cast<std::size_t>(unit(rng) * inside.size()) % inside.size()];
  const cv::Point2d centre =
      target + cv::Point2d((unit(rng) - 0.5) * 1.2 * spacing, (unit(rng) - 0.5) * 1.2 * spacing);
  const double radius = (0.5 + unit(rng)) * spacing;
  Occluder occ;
  for (int k = 0; k < 6; ++k) {
    const double ang = 2.0 * kPi * k / 6.0 + (unit(rng) - 0.5) * 0.6;
    const double rad = radius * (0.6 + 0.4 * unit(rng));
    occ.polygon_px.push_back(centre + cv::Point2d(rad * std::cos(ang), rad * std::sin(ang)));
  }
  const double grey = 40.0 + 190.0 * unit(rng);
  occ.colour = {grey, grey, grey};
  return occ;
}

// Paints the occluders over the linear image (by pixel coverage); their regions, in the same order.
std::vector<ConvexRegion> paint_occluders(cv::Mat& linear, const std::vector<Occluder>& occluders,
                                          double gamma) {
  std::vector<ConvexRegion> regions;
  for (const auto& occ : occluders) {
    regions.push_back(make_region(occ.polygon_px, linear.cols, linear.rows));
    const ConvexRegion& reg = regions.back();
    if (reg.planes.empty() || reg.bbox.area() == 0) continue;
    const cv::Vec3f oc = to_linear_bgr(occ.colour, gamma);
    for (int v = reg.bbox.y; v < reg.bbox.y + reg.bbox.height; ++v) {
      auto* px = linear.ptr<cv::Vec3f>(v);
      for (int u = reg.bbox.x; u < reg.bbox.x + reg.bbox.width; ++u) {
        const float f = static_cast<float>(region_coverage(reg, u, v));
        if (f > 0.0f) px[u] = (1.0f - f) * px[u] + f * oc;
      }
    }
  }
  return regions;
}

// A corner is visible when it is in front, inside [0, w-1] x [0, h-1] and under no occluder.
std::vector<bool> corner_visibility(const std::vector<cv::Point2d>& corners_px,
                                    const std::vector<ConvexRegion>& regions, int w, int h) {
  std::vector<bool> visible(corners_px.size());
  for (std::size_t k = 0; k < corners_px.size(); ++k) {
    const cv::Point2d& p = corners_px[k];
    bool vis = std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0.0 && p.y >= 0.0 && p.x <= w - 1.0 &&
               p.y <= h - 1.0;
    for (const auto& reg : regions) vis = vis && !region_contains(reg, p);
    visible[k] = vis;
  }
  return visible;
}

}  // namespace

RenderedFrame BoardRenderer::render(const BoardPose& pose, const RenderSettings& s,
                                    std::uint64_t seed) const {
  s.validate();
  const int w = camera_.width_px, h = camera_.height_px;
  if (!(pose.camera_centre_feet().z > 1e-6))
    throw std::invalid_argument("render: the camera must be above the ground (z > 0 in the feet frame)");

  std::mt19937_64 rng(seed);
  RenderedFrame out;
  const SensorDraw sensor = draw_sensor(rng, s, w);
  out.exposure = sensor.exposure;
  out.saturation = sensor.saturation;
  out.blur_sigma_px = sensor.blur_sigma_px;
  out.read_noise_dn = sensor.read_noise_dn;
  out.vignetting = sensor.vignetting;

  // The board, carpet and background by exact area integrals.
  const std::vector<cv::Vec3f> colour = colour_table(board_, s, out.saturation);
  cv::Mat linear = render_scene(ground_grid(board_, grid_rays_, pose, s, w),
                                outer_corner_mask(board_, camera_, pose, w, h), colour, h);

  // True corners.
  out.corners_px = project_corners(pose);

  // Occluders: the given ones, then maybe one random one over a visible corner.
  out.occluders = s.occluders;
  if (auto occ = random_occluder(rng, s, out.corners_px, board_.pattern(), w, h))
    out.occluders.push_back(std::move(*occ));
  const std::vector<ConvexRegion> regions = paint_occluders(linear, out.occluders, s.gamma);
  out.corner_visible = corner_visibility(out.corners_px, regions, w, h);

  // Lens blur in linear light, then the sensor (sensor_model.h).
  out.bgr = sensor_image(linear, s, sensor, seed);
  return out;
}

}  // namespace naoloop::vision
