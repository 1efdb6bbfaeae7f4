#include "calibration/vision/detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <utility>

#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"
#include "platform/util/config_dir.h"

namespace naoloop::vision {

namespace {

using util::kPi;

// ---------------------------------------------------------------------------------------------
// Projections and noise.

struct Projection {
  std::string name;
  cv::Mat image;           // CV_32F, full resolution
  double a_lighter = 0.0;  // +1: colour_a is lighter in this projection, -1 darker, 0 unknown
};

double luminance(const Rgb& c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b; }

bool looks_grey(const cv::Mat& bgr) {
  double sum = 0.0;
  int n = 0;
  for (int v = 0; v < bgr.rows; v += 4) {
    const auto* row = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < bgr.cols; u += 4, ++n) {
      sum += std::abs(row[u][0] - row[u][1]) + std::abs(row[u][1] - row[u][2]);
    }
  }
  return n == 0 || sum / n < 1.5;
}

// Weighted sum of the BGR channels, in float (negative weights must not clip).
cv::Mat project_bgr(const cv::Mat& bgr, float wb, float wg, float wr) {
  cv::Mat out(bgr.rows, bgr.cols, CV_32F);
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* in = bgr.ptr<cv::Vec3b>(v);
    float* o = out.ptr<float>(v);
    for (int u = 0; u < bgr.cols; ++u) o[u] = wb * in[u][0] + wg * in[u][1] + wr * in[u][2];
  }
  return out;
}

std::vector<Projection> make_projections(const cv::Mat& image, const DetectorSettings& s) {
  std::vector<Projection> out;
  double lum_sign = 0.0;
  if (s.colours) {
    const double d = luminance(s.colours->a) - luminance(s.colours->b);
    lum_sign = std::abs(d) > 25.0 ? (d > 0 ? 1.0 : -1.0) : 0.0;
  }
  if (image.channels() == 1) {
    Projection p{"luminance", cv::Mat(), lum_sign};
    image.convertTo(p.image, CV_32F);
    out.push_back(std::move(p));
    return out;
  }
  if (s.colours && !looks_grey(image)) {
    const Rgb& a = s.colours->a;
    const Rgb& b = s.colours->b;
    cv::Vec3d w(a.b - b.b, a.g - b.g, a.r - b.r);
    const double len = cv::norm(w);
    if (len > 30.0) {
      w /= len;
      out.push_back(
          {"colour",
           project_bgr(image, static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2])),
           1.0});
    }
  }
  if (out.empty() || s.try_luminance)
    out.push_back({"luminance", project_bgr(image, 0.114f, 0.587f, 0.299f), lum_sign});
  return out;
}

// Noise sigma from the median absolute response of a Laplacian-like kernel (robust to edges).
double estimate_noise(const cv::Mat& g) {
  std::vector<float> v;
  v.reserve(static_cast<std::size_t>(g.total() / 9 + 1));
  for (int y = 1; y < g.rows - 1; y += 3) {
    const float* a = g.ptr<float>(y - 1);
    const float* b = g.ptr<float>(y);
    const float* c = g.ptr<float>(y + 1);
    for (int x = 1; x < g.cols - 1; x += 3) {
      // Kernel [1 -2 1; -2 4 -2; 1 -2 1]: zero on any plane, sum of squares 36.
      const float r = a[x - 1] - 2 * a[x] + a[x + 1] - 2 * (b[x - 1] - 2 * b[x] + b[x + 1]) + c[x - 1] -
                      2 * c[x] + c[x + 1];
      v.push_back(std::abs(r));
    }
  }
  if (v.empty()) return 1.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  // |N(0, 6 sigma)| has median 0.6745 * 6 sigma. Quantisation keeps sigma above about 0.3.
  return std::max(0.3, v[v.size() / 2] / (0.6745 * 6.0));
}

float bilinear(const cv::Mat& g, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = g.ptr<float>(y0);
  const float* r1 = g.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// ---------------------------------------------------------------------------------------------
// X-junction test on a circle.

struct XJunction {
  bool ok = false;
  double line[2] = {0.0, 0.0};  // edge line directions, radians in [0, pi)
  double contrast = 0.0;
};

double wrap_pi(double a) {  // to [-pi, pi)
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

double line_angle(double a) {  // to [0, pi)
  a = std::fmod(a, kPi);
  return a < 0 ? a + kPi : a;
}

// Smallest angle between two undirected lines.
double line_diff(double a, double b) {
  const double d = std::abs(line_angle(a) - line_angle(b));
  return std::min(d, kPi - d);
}

// The grey-level profile on a circle round a candidate, kRing points.
constexpr int kRing = 48;
using Ring = std::array<double, kRing>;
using RingSigns = std::array<int, kRing>;

// A run of equal sign on the ring; first and last count steps from the walk's start.
struct Run {
  int sign, first, last, count;
  double sum;
};

// Signs of the profile against `mid`, with a dead band of 12 % of the range.
RingSigns ring_signs(const Ring& v, double mid, double range) {
  RingSigns sign{};
  for (int k = 0; k < kRing; ++k) {
    const double d = v[static_cast<std::size_t>(k)] - mid;
    sign[static_cast<std::size_t>(k)] = d > 0.12 * range ? 1 : (d < -0.12 * range ? -1 : 0);
  }
  return sign;
}

// Where the walk round the ring starts: at a sign change, else at one across a dead-band gap; -1
// when the sign never changes.
int walk_start(const RingSigns& sign) {
  int start = -1;
  for (int k = 0; k < kRing; ++k) {
    if (sign[static_cast<std::size_t>(k)] != 0 &&
        sign[static_cast<std::size_t>(k)] != sign[static_cast<std::size_t>((k + kRing - 1) % kRing)] &&
        sign[static_cast<std::size_t>((k + kRing - 1) % kRing)] != 0) {
      start = k;
      break;
    }
  }
  if (start < 0) {  // no direct sign change: look for one across a dead-band gap
    for (int k = 0; k < kRing && start < 0; ++k) {
      if (sign[static_cast<std::size_t>(k)] == 0) continue;
      int j = (k + 1) % kRing;
      while (sign[static_cast<std::size_t>(j)] == 0 && j != k) j = (j + 1) % kRing;
      if (sign[static_cast<std::size_t>(j)] != sign[static_cast<std::size_t>(k)]) start = j;
    }
  }
  return start;
}

// Walks once around from `start`, collecting runs of non-zero signs (a run the walk split is joined).
std::vector<Run> sign_runs(const Ring& v, const RingSigns& sign, int start) {
  std::vector<Run> runs;
  for (int n = 0; n < kRing; ++n) {
    const int k = (start + n) % kRing;
    const int s = sign[static_cast<std::size_t>(k)];
    if (s == 0) continue;
    if (runs.empty() || runs.back().sign != s) {
      runs.push_back({s, n, n, 0, 0.0});
    }
    runs.back().last = n;
    runs.back().count++;
    runs.back().sum += v[static_cast<std::size_t>(k)];
  }
  if (runs.size() > 1 && runs.front().sign == runs.back().sign) {  // the walk split one run
    runs.front().count += runs.back().count;
    runs.front().sum += runs.back().sum;
    runs.pop_back();
  }
  return runs;
}

// Crossing angles of the four runs: where the profile passes `mid` between consecutive runs;
// false when one is not found.
bool crossing_angles(const Ring& v, const std::vector<Run>& runs, int start, double mid,
                     std::array<double, 4>& cross) {
  for (int m = 0; m < 4; ++m) {
    const Run& r = runs[static_cast<std::size_t>(m)];
    const Run& nx = runs[static_cast<std::size_t>((m + 1) % 4)];
    const int end = (m + 1 < 4) ? nx.first : nx.first + kRing;
    double angle = -1.0;
    for (int n = r.last; n < end; ++n) {
      const double a = v[static_cast<std::size_t>((start + n) % kRing)] - mid;
      const double b = v[static_cast<std::size_t>((start + n + 1) % kRing)] - mid;
      if ((a > 0) != (b > 0) || b == 0.0) {
        const double t = a / (a - b);
        angle = 2.0 * kPi * ((start + n) + t) / kRing;
        break;
      }
    }
    if (angle < 0) return false;
    cross[static_cast<std::size_t>(m)] = angle;
  }
  return true;
}

XJunction classify_x(const cv::Mat& g, const cv::Point2d& p, double rho) {
  XJunction x;
  if (p.x - rho < 1 || p.y - rho < 1 || p.x + rho > g.cols - 2 || p.y + rho > g.rows - 2) return x;
  Ring v{};
  for (int k = 0; k < kRing; ++k) {
    const double a = 2.0 * kPi * k / kRing;
    v[static_cast<std::size_t>(k)] = bilinear(g, p.x + rho * std::cos(a), p.y + rho * std::sin(a));
  }
  Ring sorted = v;
  std::sort(sorted.begin(), sorted.end());
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < kRing / 4; ++k)
    lo += sorted[static_cast<std::size_t>(k)], hi += sorted[static_cast<std::size_t>(kRing - 1 - k)];
  lo /= kRing / 4;
  hi /= kRing / 4;
  const double range = hi - lo;
  if (!(range > 1e-6)) return x;
  const double mid = 0.5 * (hi + lo);
  // Signs with a dead band, then the cyclic runs of equal sign.
  const RingSigns sign = ring_signs(v, mid, range);
  const int start = walk_start(sign);
  if (start < 0) return x;
  const std::vector<Run> runs = sign_runs(v, sign, start);
  if (runs.size() != 4) return x;
  for (const auto& r : runs) {
    if (r.count < 2) return x;
  }
  std::array<double, 4> cross{};
  if (!crossing_angles(v, runs, start, mid, cross)) return x;
  const double m0 = runs[0].sum / runs[0].count, m1 = runs[1].sum / runs[1].count;
  const double m2 = runs[2].sum / runs[2].count, m3 = runs[3].sum / runs[3].count;
  const double contrast = std::abs(0.5 * (m0 + m2) - 0.5 * (m1 + m3));
  if (std::abs(m0 - m2) > 0.3 * contrast || std::abs(m1 - m3) > 0.3 * contrast) return x;
  // Crossings 0 and 2 lie on one line, 1 and 3 on the other.
  if (std::abs(wrap_pi(cross[2] - cross[0] - kPi)) > 0.45) return x;
  if (std::abs(wrap_pi(cross[3] - cross[1] - kPi)) > 0.45) return x;
  const auto mean_line = [](double a, double b) {
    return line_angle(0.5 * std::atan2(std::sin(2 * a) + std::sin(2 * b), std::cos(2 * a) + std::cos(2 * b)));
  };
  x.line[0] = mean_line(cross[0], cross[2]);
  x.line[1] = mean_line(cross[1], cross[3]);
  if (line_diff(x.line[0], x.line[1]) < 0.3) return x;
  x.contrast = contrast;
  x.ok = true;
  return x;
}

// ---------------------------------------------------------------------------------------------
// Candidates.

struct Candidate {
  cv::Point2d p;  // work resolution
  double score = 0.0;
  double line[2] = {0.0, 0.0};
  double contrast = 0.0;
};

std::vector<Candidate> find_candidates(const cv::Mat& smooth, double min_contrast, int max_candidates) {
  // Saddle response: minus the Hessian determinant (central differences of the smoothed image).
  cv::Mat s(smooth.rows, smooth.cols, CV_32F, cv::Scalar(0));
  for (int y = 1; y < smooth.rows - 1; ++y) {
    const float* a = smooth.ptr<float>(y - 1);
    const float* b = smooth.ptr<float>(y);
    const float* c = smooth.ptr<float>(y + 1);
    float* o = s.ptr<float>(y);
    for (int x = 1; x < smooth.cols - 1; ++x) {
      const float ixx = b[x + 1] - 2 * b[x] + b[x - 1];
      const float iyy = c[x] - 2 * b[x] + a[x];
      const float ixy = 0.25f * (c[x + 1] - c[x - 1] - a[x + 1] + a[x - 1]);
      o[x] = ixy * ixy - ixx * iyy;
    }
  }
  cv::Mat dil;
  cv::dilate(s, dil, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  double smax = 0.0;
  cv::minMaxLoc(s, nullptr, &smax);
  const float thr = static_cast<float>(std::max(1e-3 * smax, 1e-9));
  struct Peak {
    int x, y;
    float s;
  };
  std::vector<Peak> peaks;
  const int margin = 4;
  for (int y = margin; y < s.rows - margin; ++y) {
    const float* sr = s.ptr<float>(y);
    const float* dr = dil.ptr<float>(y);
    for (int x = margin; x < s.cols - margin; ++x) {
      if (sr[x] > thr && sr[x] >= dr[x]) peaks.push_back({x, y, sr[x]});
    }
  }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.s > b.s; });
  if (peaks.size() > static_cast<std::size_t>(3 * max_candidates))
    peaks.resize(static_cast<std::size_t>(3 * max_candidates));
  std::vector<Candidate> out;
  for (const auto& pk : peaks) {
    const auto at = [&](int dx, int dy) { return static_cast<double>(s.at<float>(pk.y + dy, pk.x + dx)); };
    const double c = at(0, 0);
    const double ddx = at(1, 0) + at(-1, 0) - 2 * c, ddy = at(0, 1) + at(0, -1) - 2 * c;
    const double ox = ddx < 0 ? std::clamp(-0.5 * (at(1, 0) - at(-1, 0)) / ddx, -0.5, 0.5) : 0.0;
    const double oy = ddy < 0 ? std::clamp(-0.5 * (at(0, 1) - at(0, -1)) / ddy, -0.5, 0.5) : 0.0;
    const cv::Point2d p(pk.x + ox, pk.y + oy);
    XJunction best;
    for (double rho : {4.5, 3.0}) {
      best = classify_x(smooth, p, rho);
      if (best.ok) break;
    }
    if (!best.ok || best.contrast < min_contrast) continue;
    Candidate cand;
    cand.p = p;
    cand.score = pk.s;
    cand.line[0] = best.line[0];
    cand.line[1] = best.line[1];
    cand.contrast = best.contrast;
    out.push_back(cand);
    if (out.size() >= static_cast<std::size_t>(max_candidates)) break;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Lattice growing.

using Index = std::pair<int, int>;

struct Node {
  int cand = -1;
  cv::Point2d axis[2];  // unit image directions of +i and +j here
};

struct Lattice {
  std::map<Index, Node> nodes;
  bool consistent = true;
  int imin = 0, imax = -1, jmin = 0, jmax = -1;
  int ni() const { return imax - imin + 1; }
  int nj() const { return jmax - jmin + 1; }
  bool rectangular() const { return static_cast<int>(nodes.size()) == ni() * nj(); }
};

cv::Point2d unit_dir(double angle) { return {std::cos(angle), std::sin(angle)}; }

double dot(const cv::Point2d& a, const cv::Point2d& b) { return a.x * b.x + a.y * b.y; }
double cross(const cv::Point2d& a, const cv::Point2d& b) { return a.x * b.y - a.y * b.x; }
double norm(const cv::Point2d& a) { return std::hypot(a.x, a.y); }

// The candidate line most parallel to `dir`, as a unit vector pointing along `dir`; its angle error.
std::pair<cv::Point2d, double> matching_line(const Candidate& c, const cv::Point2d& dir) {
  cv::Point2d best;
  double best_err = 10.0;
  for (double l : c.line) {
    cv::Point2d u = unit_dir(l);
    if (dot(u, dir) < 0) u = -u;
    const double err = std::acos(std::clamp(dot(u, dir) / std::max(norm(dir), 1e-12), -1.0, 1.0));
    if (err < best_err) best_err = err, best = u;
  }
  return {best, best_err};
}

// Two lattices cover the same board when most corners of one lie close to corners of the other.
bool same_board(const Lattice& a, const Lattice& b, const std::vector<Candidate>& cands) {
  double spacing = 1e18;
  for (const auto& [idx, n] : a.nodes) {
    const auto right = a.nodes.find({idx.first, idx.second + 1});
    if (right != a.nodes.end()) {
      spacing = std::min(spacing, norm(cands[static_cast<std::size_t>(right->second.cand)].p -
                                       cands[static_cast<std::size_t>(n.cand)].p));
    }
  }
  if (spacing > 1e17) spacing = 10.0;
  int close = 0;
  for (const auto& [ib, nb] : b.nodes) {
    for (const auto& [ia, na] : a.nodes) {
      if (norm(cands[static_cast<std::size_t>(nb.cand)].p - cands[static_cast<std::size_t>(na.cand)].p) <
          0.3 * spacing) {
        ++close;
        break;
      }
    }
  }
  return 2 * close >= static_cast<int>(b.nodes.size());
}

Lattice grow_lattice(const std::vector<Candidate>& cands, int seed, double max_step) {
  Lattice lat;
  std::vector<Index> owner(cands.size(), Index{INT32_MIN, INT32_MIN});
  Node n0;
  n0.cand = seed;
  n0.axis[0] = unit_dir(cands[static_cast<std::size_t>(seed)].line[0]);
  n0.axis[1] = unit_dir(cands[static_cast<std::size_t>(seed)].line[1]);
  lat.nodes[{0, 0}] = n0;
  owner[static_cast<std::size_t>(seed)] = {0, 0};
  std::vector<Index> queue{{0, 0}};
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const Index at = queue[qi];
    for (int k = 0; k < 2; ++k) {
      for (int sgn : {1, -1}) {
        const Index target{at.first + (k == 0 ? sgn : 0), at.second + (k == 1 ? sgn : 0)};
        if (lat.nodes.count(target)) continue;
        const Node node = lat.nodes.at(at);
        const cv::Point2d p = cands[static_cast<std::size_t>(node.cand)].p;
        const Index behind{at.first - (k == 0 ? sgn : 0), at.second - (k == 1 ? sgn : 0)};
        const auto bit = lat.nodes.find(behind);
        cv::Point2d e = sgn * node.axis[k];
        double step_len = -1.0;
        cv::Point2d pred;
        if (bit != lat.nodes.end()) {
          const cv::Point2d step = p - cands[static_cast<std::size_t>(bit->second.cand)].p;
          step_len = norm(step);
          e = step / step_len;
          pred = p + step;
        }
        int best = -1;
        double best_key = 1e18;
        for (std::size_t ci = 0; ci < cands.size(); ++ci) {
          if (static_cast<int>(ci) == node.cand) continue;
          const cv::Point2d d = cands[ci].p - p;
          const double along = dot(d, e);
          if (along < 2.5 || along > max_step) continue;
          if (std::abs(cross(d, e)) > 0.2 * along + 0.75) continue;
          if (step_len > 0 && norm(cands[ci].p - pred) > 0.3 * step_len) continue;
          if (matching_line(cands[ci], e).second > 0.21) continue;
          if (matching_line(cands[ci], node.axis[1 - k]).second > 0.5) continue;
          const double key = step_len > 0 ? norm(cands[ci].p - pred) : along;
          if (key < best_key) best_key = key, best = static_cast<int>(ci);
        }
        if (best < 0) continue;
        if (owner[static_cast<std::size_t>(best)].first != INT32_MIN) {  // reached again at another index
          lat.consistent = false;
          return lat;
        }
        Node n;
        n.cand = best;
        const cv::Point2d step = cands[static_cast<std::size_t>(best)].p - p;
        n.axis[k] = sgn * step / norm(step);
        n.axis[1 - k] = matching_line(cands[static_cast<std::size_t>(best)], node.axis[1 - k]).first;
        lat.nodes[target] = n;
        owner[static_cast<std::size_t>(best)] = target;
        queue.push_back(target);
        if (lat.nodes.size() > 5000) {
          lat.consistent = false;
          return lat;
        }
      }
    }
  }
  lat.imin = lat.jmin = INT32_MAX;
  lat.imax = lat.jmax = INT32_MIN;
  for (const auto& [idx, n] : lat.nodes) {
    lat.imin = std::min(lat.imin, idx.first), lat.imax = std::max(lat.imax, idx.first);
    lat.jmin = std::min(lat.jmin, idx.second), lat.jmax = std::max(lat.jmax, idx.second);
  }
  return lat;
}

// ---------------------------------------------------------------------------------------------
// Orientation: lattice (i, j) -> pattern (r, c).

struct Orientation {
  bool transpose = false;  // r from j, c from i
  bool flip_r = false;
  bool flip_c = false;
};

// Corner grid in pattern order (row-major) from a lattice and an orientation.
std::vector<cv::Point2d> ordered_points(const Lattice& lat, const std::vector<Candidate>& cands,
                                        const Orientation& o, const PatternSize& pat) {
  std::vector<cv::Point2d> pts(static_cast<std::size_t>(pat.count()));
  for (const auto& [idx, n] : lat.nodes) {
    const int i = idx.first - lat.imin, j = idx.second - lat.jmin;
    int r = o.transpose ? j : i;
    int c = o.transpose ? i : j;
    if (o.flip_r) r = pat.rows - 1 - r;
    if (o.flip_c) c = pat.cols - 1 - c;
    pts[static_cast<std::size_t>(r * pat.cols + c)] = cands[static_cast<std::size_t>(n.cand)].p;
  }
  return pts;
}

// Mean of g over a small disc.
double disc_mean(const cv::Mat& g, const cv::Point2d& c, double radius) {
  double sum = 0.0;
  int n = 0;
  const int r = std::max(1, static_cast<int>(radius));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy > r * r) continue;
      const int x = static_cast<int>(std::lround(c.x)) + dx, y = static_cast<int>(std::lround(c.y)) + dy;
      if (x < 0 || y < 0 || x >= g.cols || y >= g.rows) continue;
      sum += g.at<float>(y, x);
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

cv::Point2d square_centre(const std::vector<cv::Point2d>& pts, const PatternSize& pat, int r, int c) {
  const auto at = [&](int rr, int cc) { return pts[static_cast<std::size_t>(rr * pat.cols + cc)]; };
  return 0.25 * (at(r, c) + at(r, c + 1) + at(r + 1, c) + at(r + 1, c + 1));
}

double mean_spacing(const std::vector<cv::Point2d>& pts, const PatternSize& pat) {
  double sum = 0.0;
  int n = 0;
  for (int r = 0; r < pat.rows; ++r) {
    for (int c = 0; c < pat.cols; ++c) {
      const cv::Point2d p = pts[static_cast<std::size_t>(r * pat.cols + c)];
      if (c + 1 < pat.cols) sum += norm(pts[static_cast<std::size_t>(r * pat.cols + c + 1)] - p), ++n;
      if (r + 1 < pat.rows) sum += norm(pts[static_cast<std::size_t>((r + 1) * pat.cols + c)] - p), ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

std::vector<cv::Point2f> ideal_grid(const PatternSize& pat) {
  std::vector<cv::Point2f> out;
  for (int r = 0; r < pat.rows; ++r) {
    for (int c = 0; c < pat.cols; ++c) out.emplace_back(static_cast<float>(c), static_cast<float>(r));
  }
  return out;
}

cv::Point2d apply_h(const cv::Matx33d& h, double x, double y) {
  const double w = h(2, 0) * x + h(2, 1) * y + h(2, 2);
  return {(h(0, 0) * x + h(0, 1) * y + h(0, 2)) / w, (h(1, 0) * x + h(1, 1) * y + h(1, 2)) / w};
}

cv::Matx33d fit_homography(const std::vector<cv::Point2d>& pts, const PatternSize& pat) {
  std::vector<cv::Point2f> img(pts.begin(), pts.end());
  const cv::Mat h = cv::findHomography(ideal_grid(pat), img, 0);
  if (h.empty()) return cv::Matx33d::zeros();
  return cv::Matx33d(h);
}

struct Attempt {
  Detection det;
  int rank = 0;  // how far it got, to report the most telling failure
};

}  // namespace

// ---------------------------------------------------------------------------------------------

void DetectorSettings::validate() const {
  if (!(min_contrast >= 0.0) || !(min_snr >= 0.0) || !(max_misfit > 0.0) || !(max_misfit_noise >= 0.0) ||
      !(max_grid_error > 0.0) || !(orientation_margin >= 0.0) || max_candidates < 4 || max_seeds < 1 ||
      !(refine_blur_px > 0.0 && refine_blur_px < 5.0) ||
      !(min_contrast_ratio >= 0.0 && min_contrast_ratio <= 1.0) || !(misfit_ratio >= 1.0) ||
      !(max_misfit_cap >= max_misfit)) {
    throw std::invalid_argument("detector settings out of range");
  }
}

DetectorSettings detector_settings_for(const Checkerboard& board) {
  DetectorSettings s;
  s.colours = BoardColours{board.colour_a, board.colour_b};
  return s;
}

DetectorSettings load_detector_settings(const std::string& path, DetectorSettings s) {
  const config::Fields root = config::YamlFile::load(path).root();
  root.allow_only({"min_contrast", "min_snr", "max_misfit", "misfit_ratio", "max_misfit_cap",
                   "max_misfit_noise", "min_contrast_ratio", "max_grid_error", "orientation_margin",
                   "refine_blur_px", "try_luminance", "max_candidates", "max_seeds"});
  using config::Range;
  s.min_contrast = root.number_or("min_contrast", s.min_contrast, Range::closed(0.0, 255.0));
  s.min_snr = root.number_or("min_snr", s.min_snr, Range::closed(0.0, 1e4));
  s.max_misfit = root.number_or("max_misfit", s.max_misfit, Range::positive(10.0));
  s.misfit_ratio = root.number_or("misfit_ratio", s.misfit_ratio, Range::closed(1.0, 1e3));
  s.max_misfit_cap = root.number_or("max_misfit_cap", s.max_misfit_cap, Range::positive(10.0));
  s.max_misfit_noise = root.number_or("max_misfit_noise", s.max_misfit_noise, Range::closed(0.0, 1e3));
  s.min_contrast_ratio = root.number_or("min_contrast_ratio", s.min_contrast_ratio, Range::closed(0.0, 1.0));
  s.max_grid_error = root.number_or("max_grid_error", s.max_grid_error, Range::positive(10.0));
  s.orientation_margin = root.number_or("orientation_margin", s.orientation_margin, Range::closed(0.0, 10.0));
  s.refine_blur_px = root.number_or("refine_blur_px", s.refine_blur_px, {0.0, 5.0, true, true});
  s.try_luminance = root.flag_or("try_luminance", s.try_luminance);
  s.max_candidates = root.integer_or("max_candidates", s.max_candidates, 4, 100000);
  s.max_seeds = root.integer_or("max_seeds", s.max_seeds, 1, 10000);
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw util::InputError(path, "", e.what());
  }
  return s;
}

std::string default_detector_settings_path() { return util::config_path("vision/detector.yaml"); }

MarkerDetector::MarkerDetector(PatternSize pattern, DetectorSettings settings)
    : pattern_(pattern), settings_(std::move(settings)) {
  if (pattern_.cols < 2 || pattern_.rows < 2 || pattern_.cols > 64 || pattern_.rows > 64) {
    throw std::invalid_argument("pattern must have 2..64 inner corners each way");
  }
  settings_.validate();
}

namespace {

// ---------------------------------------------------------------------------------------------
// The search in one projection, phase by phase (detector.h, steps 2 to 5).

// Step 2: candidates are searched at a working width of at most this, smoothed by this blur, with a
// contrast threshold of this fraction of the corner threshold (the working image is smoothed) and a
// noise floor in DN.
constexpr int kMaxSearchWidthPx = 800;
constexpr double kCandidateBlurSigmaPx = 1.0;
constexpr double kCandidateContrastFraction = 0.5;
constexpr double kMinSearchNoiseDn = 0.3;
// Step 3: a square's brightness is the mean over a disc of this fraction of the corner spacing; the
// squares alternate when each differs from the mean by this fraction of the corner contrast.
constexpr double kSquareSampleRadius = 0.15;
constexpr double kMinAlternation = 0.2;
// Step 3: one step beyond each side, X-junctions are looked for on circles of this fraction of the
// spacing (at least kMinBeyondRadiusPx), at this fraction of the board's corner contrast.
constexpr double kBeyondRadiusFraction = 0.25;
constexpr double kMinBeyondRadiusPx = 2.5;
constexpr double kBeyondContrastFraction = 0.4;
// Step 4: the fit window's radius: at most kRefineRadiusPx (per kRefineReferenceWidthPx of image
// width, never less), at most this fraction of the distance to the neighbouring grid lines, and at
// least kMinRefineRadiusPx.
constexpr double kRefineRadiusPx = 12.0;
constexpr double kRefineReferenceWidthPx = 900.0;
constexpr double kRefineWindowFraction = 0.45;
constexpr double kMinRefineRadiusPx = 2.5;
// Step 5: a fitted corner's edges may deviate this much from the grid's lines (15 deg).
constexpr double kMaxEdgeDeviationRad = 0.26;
// Quality: the signal-to-noise ratio at which q_snr reaches 1 - 1/e.
constexpr double kQualitySnrScale = 20.0;

// How far an attempt got: the most telling failure over the projections is reported.
enum Rank : int {
  kRankCandidates = 1,
  kRankLattice = 2,
  kRankAmbiguous = 3,
  kRankOrder = 4,
  kRankBoardEnds = 5,
  kRankRefinement = 6,
  kRankCornerChecks = 7,
  kRankFound = 8,
};

struct Failure {
  std::string reason;
  int rank = 0;
};

// What the phases of one projection's search share.
struct Search {
  const Projection& projection;
  const PatternSize& pat;
  const DetectorSettings& s;
  cv::Mat work;          // the projection at most kMaxSearchWidthPx wide
  cv::Mat smooth;        // `work`, blurred for the candidate search
  double scale = 1.0;    // full resolution / work resolution
  double sigma_n = 0.0;  // noise sigma of the full-resolution projection
  const cv::Mat& full() const { return projection.image; }
};

Search prepare_search(const Projection& proj, const PatternSize& pat, const DetectorSettings& s) {
  Search search{proj, pat, s, proj.image, cv::Mat(), 1.0, estimate_noise(proj.image)};
  while (search.work.cols > kMaxSearchWidthPx) {
    cv::Mat half;
    cv::pyrDown(search.work, half);
    search.work = half;
    search.scale *= 2.0;
  }
  cv::GaussianBlur(search.work, search.smooth, cv::Size(0, 0), kCandidateBlurSigmaPx, kCandidateBlurSigmaPx,
                   cv::BORDER_REFLECT);
  return search;
}

// Step 2: X-junction candidates in the working image.
std::optional<Failure> search_candidates(const Search& x, std::vector<Candidate>* cands) {
  const double work_noise = x.sigma_n / x.scale;
  const double min_c = std::max(x.s.min_contrast, x.s.min_snr * std::max(work_noise, kMinSearchNoiseDn)) *
                       kCandidateContrastFraction;
  *cands = find_candidates(x.smooth, min_c, x.s.max_candidates);
  if (cands->size() < static_cast<std::size_t>(x.pat.count())) {
    return Failure{"too few corner candidates (" + std::to_string(cands->size()) + " for " +
                       std::to_string(x.pat.count()) + " corners)",
                   kRankCandidates};
  }
  return std::nullopt;
}

// Step 3: lattices grown from seeds, strongest first; exactly one complete grid of the pattern's size.
std::optional<Failure> find_board_lattice(const Search& x, const std::vector<Candidate>& cands,
                                          Lattice* board) {
  const PatternSize& pat = x.pat;
  std::vector<int> order(cands.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return cands[static_cast<std::size_t>(a)].score > cands[static_cast<std::size_t>(b)].score;
  });
  std::vector<bool> visited(cands.size(), false);
  const double max_step = 0.5 * std::hypot(x.work.cols, x.work.rows);
  std::vector<Lattice> matches;
  int best_size = 0;
  std::string best_reason = "no checkerboard grid found";
  int seeds = 0;
  for (int seed : order) {
    if (visited[static_cast<std::size_t>(seed)]) continue;
    if (++seeds > x.s.max_seeds) break;
    Lattice lat = grow_lattice(cands, seed, max_step);
    visited[static_cast<std::size_t>(seed)] = true;
    if (!lat.consistent || lat.nodes.size() < 2) continue;  // its members may still seed a good grid
    if (lat.rectangular()) {
      // Any seed on a complete grid grows the same grid. An incomplete one may have picked up a stray
      // candidate at an ambiguous step; a seed elsewhere on it may still grow the complete grid.
      for (const auto& [idx, n] : lat.nodes) visited[static_cast<std::size_t>(n.cand)] = true;
    }
    const int size = static_cast<int>(lat.nodes.size());
    const bool dims_ok =
        (lat.ni() == pat.rows && lat.nj() == pat.cols) || (lat.ni() == pat.cols && lat.nj() == pat.rows);
    if (lat.rectangular() && dims_ok) {
      // The same board grown again from another seed (through a duplicate candidate) is no second board.
      bool seen = false;
      for (const auto& m : matches) seen = seen || same_board(m, lat, cands);
      if (!seen) matches.push_back(std::move(lat));
      continue;
    }
    if (size > best_size) {
      best_size = size;
      const int a = std::min(lat.ni(), lat.nj()), b = std::max(lat.ni(), lat.nj());
      const int pa = std::min(pat.rows, pat.cols), pb = std::max(pat.rows, pat.cols);
      const std::string dims = std::to_string(b) + "x" + std::to_string(a);
      if (!lat.rectangular()) {
        best_reason = "incomplete grid (" + std::to_string(size) + " corners in a " + dims + " frame)";
      } else if (a >= pa && b >= pb) {
        best_reason = "board has more corners (" + dims + ") than the pattern";
      } else {
        best_reason = "partial board (" + dims + " corners)";
      }
    }
  }
  if (matches.empty()) return Failure{best_reason, kRankLattice};
  if (matches.size() > 1) {
    return Failure{"ambiguous: " + std::to_string(matches.size()) + " boards of this pattern in view",
                   kRankAmbiguous};
  }
  *board = std::move(matches.front());
  return std::nullopt;
}

double mean_corner_contrast(const Lattice& lat, const std::vector<Candidate>& cands) {
  double sum = 0.0;
  for (const auto& [idx, n] : lat.nodes) sum += cands[static_cast<std::size_t>(n.cand)].contrast;
  return sum / static_cast<double>(lat.nodes.size());
}

// An orientation of the lattice with its corners in pattern order and its image-up score.
struct ScoredOrientation {
  Orientation o;
  std::vector<cv::Point2d> pts;
  double score;
};

// The orientations that keep the board's handedness, scored by how nearly rows run left to right
// and columns top to bottom.
std::vector<ScoredOrientation> unmirrored_orientations(const Lattice& lat,
                                                       const std::vector<Candidate>& cands,
                                                       const PatternSize& pat) {
  std::vector<ScoredOrientation> options;
  for (int t = 0; t < 2; ++t) {
    const bool transpose = t == 1;
    const int rows = transpose ? lat.nj() : lat.ni();
    const int cols = transpose ? lat.ni() : lat.nj();
    if (rows != pat.rows || cols != pat.cols) continue;
    for (int fr = 0; fr < 2; ++fr) {
      for (int fc = 0; fc < 2; ++fc) {
        Orientation o{transpose, fr == 1, fc == 1};
        auto pts = ordered_points(lat, cands, o, pat);
        cv::Point2d col_dir(0, 0), row_dir(0, 0);
        for (int r = 0; r < pat.rows; ++r) {
          col_dir += pts[static_cast<std::size_t>(r * pat.cols + pat.cols - 1)] -
                     pts[static_cast<std::size_t>(r * pat.cols)];
        }
        for (int c = 0; c < pat.cols; ++c) {
          row_dir +=
              pts[static_cast<std::size_t>((pat.rows - 1) * pat.cols + c)] - pts[static_cast<std::size_t>(c)];
        }
        if (cross(col_dir, row_dir) <= 0) continue;  // mirrored
        const double score = col_dir.x / norm(col_dir) + row_dir.y / norm(row_dir);
        options.push_back({o, std::move(pts), score});
      }
    }
  }
  return options;
}

// Step 3, corner order: handedness, the squares' light / dark alternation (in work resolution),
// colour, then image-up. The corners in corner-id order at work resolution.
std::optional<Failure> order_corners(const Search& x, const Lattice& lat, const std::vector<Candidate>& cands,
                                     std::vector<cv::Point2d>* work_pts) {
  const PatternSize& pat = x.pat;
  std::vector<ScoredOrientation> options = unmirrored_orientations(lat, cands, pat);
  if (options.empty()) return Failure{"degenerate grid", kRankOrder};
  const std::vector<cv::Point2d>& pts = options.front().pts;
  const double spacing = mean_spacing(pts, pat);
  std::vector<double> vals;
  for (int r = 0; r + 1 < pat.rows; ++r) {
    for (int c = 0; c + 1 < pat.cols; ++c)
      vals.push_back(disc_mean(x.smooth, square_centre(pts, pat, r, c), kSquareSampleRadius * spacing));
  }
  double mid = 0.0;
  for (double v : vals) mid += v;
  mid /= static_cast<double>(vals.size());
  const double corner_contrast = mean_corner_contrast(lat, cands);
  const double sign0 = vals[0] > mid ? 1.0 : -1.0;
  for (int r = 0; r + 1 < pat.rows; ++r) {
    for (int c = 0; c + 1 < pat.cols; ++c) {
      const double v = vals[static_cast<std::size_t>(r * (pat.cols - 1) + c)] - mid;
      const double expect = ((r + c) % 2 == 0) ? sign0 : -sign0;
      if (pat.rows * pat.cols > 4 && (v * expect < kMinAlternation * corner_contrast)) {
        return Failure{"squares do not alternate like a checkerboard", kRankOrder};
      }
    }
  }
  // The square diagonally inside corner 0: colour_a when the colours are known; otherwise, for a
  // pattern whose half-turn swaps the square colours (rows + cols odd), the darker one.
  double want = 0.0;
  if (x.s.colours && x.projection.a_lighter != 0.0) {
    want = x.projection.a_lighter;
  } else if ((pat.rows + pat.cols) % 2 == 1) {
    want = -1.0;
  }
  if (want != 0.0) {
    std::vector<ScoredOrientation> kept;
    for (auto& opt : options) {
      const double v =
          disc_mean(x.smooth, square_centre(opt.pts, pat, 0, 0), kSquareSampleRadius * spacing) - mid;
      if (v * want > 0) kept.push_back(std::move(opt));
    }
    if (kept.empty()) return Failure{"square colours do not match the board", kRankOrder};
    options = std::move(kept);
  }
  std::sort(options.begin(), options.end(),
            [](const ScoredOrientation& a, const ScoredOrientation& b) { return a.score > b.score; });
  if (options.size() > 1 && options[0].score - options[1].score < x.s.orientation_margin) {
    return Failure{"orientation ambiguous: the image roll is too close to the limit to tell the top row",
                   kRankOrder};
  }
  *work_pts = options.front().pts;
  return std::nullopt;
}

// Step 3, board ends: one step beyond each side the board must end (no X-junction there), inside
// the image.
std::optional<Failure> check_board_ends(const Search& x, const Lattice& lat,
                                        const std::vector<Candidate>& cands,
                                        const std::vector<cv::Point2d>& work_pts) {
  const PatternSize& pat = x.pat;
  const double work_spacing = mean_spacing(work_pts, pat);
  const cv::Matx33d h = fit_homography(work_pts, pat);
  const double cc = mean_corner_contrast(lat, cands);
  const std::array<std::pair<const char*, int>, 4> sides{
      {{"top", 0}, {"bottom", 1}, {"left", 2}, {"right", 3}}};
  for (const auto& [name, side] : sides) {
    const int n = side < 2 ? pat.cols : pat.rows;
    int inside = 0, xs = 0;
    for (int k = 0; k < n; ++k) {
      cv::Point2d q;
      if (side == 0) q = apply_h(h, k, -1.0);
      if (side == 1) q = apply_h(h, k, pat.rows);
      if (side == 2) q = apply_h(h, -1.0, k);
      if (side == 3) q = apply_h(h, pat.cols, k);
      const double rho = std::max(kMinBeyondRadiusPx, kBeyondRadiusFraction * work_spacing);
      if (!(q.x - rho >= 1 && q.y - rho >= 1 && q.x + rho <= x.work.cols - 2 && q.y + rho <= x.work.rows - 2))
        continue;
      ++inside;
      const XJunction xj = classify_x(x.smooth, q, rho);
      if (xj.ok && xj.contrast > kBeyondContrastFraction * cc) ++xs;
    }
    if (inside == 0)
      return Failure{std::string("board runs out of the image at the ") + name, kRankBoardEnds};
    if (2 * xs >= inside) {
      return Failure{std::string("board has more corners than the pattern (") + name + ")", kRankBoardEnds};
    }
  }
  return std::nullopt;
}

// Step 4: each corner fitted at full resolution with the X-junction model (corner_refine.h) in a
// lightly blurred copy of the board's region; the fits' checks of step 5 that need only one corner.
std::optional<Failure> refine_corners(const Search& x, const std::vector<cv::Point2d>& work_pts,
                                      std::vector<cv::Point2d>* corners, std::vector<XCornerFit>* fits,
                                      double* fit_noise) {
  const PatternSize& pat = x.pat;
  const DetectorSettings& s = x.s;
  const cv::Mat& full = x.full();
  std::vector<cv::Point2d>& pts = *corners;
  pts.resize(work_pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k)
    pts[k] = (work_pts[k] + cv::Point2d(0.5, 0.5)) * x.scale - cv::Point2d(0.5, 0.5);
  const double radius_cap = kRefineRadiusPx * std::max(1.0, full.cols / kRefineReferenceWidthPx);
  // A light blur makes every edge at least a few tenths of a pixel wide, so the smooth model matches it
  // at any sub-pixel phase (a sharp edge sampled at pixel centres locks the fit to the pixel grid).
  // Blur only the board's region (plus the windows and the blur kernel) into a full-size image.
  cv::Rect roi = cv::boundingRect(std::vector<cv::Point2f>(pts.begin(), pts.end()));
  const int pad = static_cast<int>(std::ceil(radius_cap + 4.0 * s.refine_blur_px)) + 2;
  roi = cv::Rect(roi.x - pad, roi.y - pad, roi.width + 2 * pad, roi.height + 2 * pad) &
        cv::Rect(0, 0, full.cols, full.rows);
  cv::Mat fit_image(full.size(), CV_32F, cv::Scalar(0));
  cv::GaussianBlur(full(roi), fit_image(roi), cv::Size(0, 0), s.refine_blur_px, s.refine_blur_px,
                   cv::BORDER_REFLECT);
  // White noise of sigma_n has sigma_n / (2 sqrt(pi) b) after a Gaussian blur of b.
  *fit_noise = x.sigma_n / (2.0 * std::sqrt(kPi) * s.refine_blur_px);
  fits->resize(pts.size());
  for (int r = 0; r < pat.rows; ++r) {
    for (int c = 0; c < pat.cols; ++c) {
      const auto at_rc = [&](int rr, int cc) { return pts[static_cast<std::size_t>(rr * pat.cols + cc)]; };
      const cv::Point2d p = at_rc(r, c);
      const cv::Point2d along_c = (c + 1 < pat.cols ? at_rc(r, c + 1) : p) - (c > 0 ? at_rc(r, c - 1) : p);
      const cv::Point2d along_r = (r + 1 < pat.rows ? at_rc(r + 1, c) : p) - (r > 0 ? at_rc(r - 1, c) : p);
      const cv::Point2d uc = along_c / norm(along_c), ur = along_r / norm(along_r);
      // Distance to the neighbouring parallel lines bounds the window.
      double dmin = 1e18;
      for (int dr : {-1, 1}) {
        if (r + dr >= 0 && r + dr < pat.rows)
          dmin = std::min(dmin, std::abs(cross(uc, at_rc(r + dr, c) - p)));
      }
      for (int dc : {-1, 1}) {
        if (c + dc >= 0 && c + dc < pat.cols)
          dmin = std::min(dmin, std::abs(cross(ur, at_rc(r, c + dc) - p)));
      }
      const double radius = std::min(radius_cap, kRefineWindowFraction * dmin);
      XCornerFit& fit = (*fits)[static_cast<std::size_t>(r * pat.cols + c)];
      if (radius < kMinRefineRadiusPx)
        return Failure{"squares too small to refine the corners", kRankRefinement};
      fit = fit_x_corner(fit_image, p, std::atan2(uc.y, uc.x), std::atan2(ur.y, ur.x), radius);
      const std::string where = "corner " + std::to_string(r * pat.cols + c);
      if (!fit.ok) {
        return Failure{where + ": refinement failed (near the image border or not a corner)",
                       kRankRefinement};
      }
      const double snr = fit.contrast / x.sigma_n;
      if (fit.contrast < s.min_contrast || snr < s.min_snr)
        return Failure{where + ": contrast too low", kRankRefinement};
      const double e1 = std::min(line_diff(fit.phi1_rad, std::atan2(uc.y, uc.x)),
                                 line_diff(fit.phi2_rad, std::atan2(uc.y, uc.x)));
      const double e2 = std::min(line_diff(fit.phi1_rad, std::atan2(ur.y, ur.x)),
                                 line_diff(fit.phi2_rad, std::atan2(ur.y, ur.x)));
      if (e1 > kMaxEdgeDeviationRad || e2 > kMaxEdgeDeviationRad) {
        return Failure{where + ": edges do not follow the grid", kRankRefinement};
      }
      pts[static_cast<std::size_t>(r * pat.cols + c)] = fit.position_px;
    }
  }
  return std::nullopt;
}

// Step 5, misfit and contrast against the board's own typical corner: something covering part of a
// corner's window (a foot, a hand, the image border) leaves a sector that the model cannot follow,
// and lowers the corner's contrast. The median tells how well the model suits this image at all
// (sharpness, compression, print). The board's quality: its weakest corner's.
std::optional<Failure> check_corner_fits(const Search& x, const std::vector<XCornerFit>& fits,
                                         double fit_noise, double* quality) {
  const DetectorSettings& s = x.s;
  const auto median_of = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  std::vector<double> misfit, contrast;
  for (const auto& f : fits) {
    misfit.push_back(f.max_sector_rms / f.contrast);
    contrast.push_back(f.contrast);
  }
  const double median_misfit = median_of(misfit), median_contrast = median_of(contrast);
  const double allowed = std::min(s.max_misfit_cap, std::max(s.max_misfit, s.misfit_ratio * median_misfit));
  *quality = 1.0;
  for (std::size_t k = 0; k < fits.size(); ++k) {
    const XCornerFit& f = fits[k];
    const double limit = allowed * f.contrast + s.max_misfit_noise * fit_noise;
    if (f.max_sector_rms > limit) {
      return Failure{
          "corner " + std::to_string(k) + ": does not look like a clean corner (occluded or cluttered)",
          kRankCornerChecks};
    }
    if (f.contrast < s.min_contrast_ratio * median_contrast) {
      return Failure{"corner " + std::to_string(k) + ": contrast well below the others (partly hidden?)",
                     kRankCornerChecks};
    }
    const double q_fit = std::clamp(1.0 - f.max_sector_rms / (s.max_misfit_cap * f.contrast), 0.0, 1.0);
    const double q_snr = 1.0 - std::exp(-(f.contrast / x.sigma_n) / kQualitySnrScale);
    *quality = std::min(*quality, std::sqrt(q_fit * q_snr));
  }
  return std::nullopt;
}

// Step 5: the refined grid must be close to a homography of the ideal grid.
std::optional<Failure> check_regular_grid(const Search& x, const std::vector<cv::Point2d>& pts) {
  const PatternSize& pat = x.pat;
  const cv::Matx33d h = fit_homography(pts, pat);
  const double spacing = mean_spacing(pts, pat);
  double sq = 0.0;
  for (int r = 0; r < pat.rows; ++r) {
    for (int c = 0; c < pat.cols; ++c) {
      const cv::Point2d d = apply_h(h, c, r) - pts[static_cast<std::size_t>(r * pat.cols + c)];
      sq += dot(d, d);
    }
  }
  const double rms = std::sqrt(sq / pat.count()) / std::max(spacing, 1e-9);
  if (!(rms <= x.s.max_grid_error)) return Failure{"corners do not form a regular grid", kRankCornerChecks};
  return std::nullopt;
}

Attempt detect_in_projection(const Projection& proj, const PatternSize& pat, const DetectorSettings& s) {
  Attempt at;
  Detection& det = at.det;
  det.projection = proj.name;
  const Search search = prepare_search(proj, pat, s);
  det.noise_sigma = search.sigma_n;
  const auto failed = [&](const Failure& f) {
    det.reason = f.reason;
    at.rank = f.rank;
    return at;
  };
  std::vector<Candidate> cands;
  if (auto f = search_candidates(search, &cands)) return failed(*f);
  Lattice lattice;
  if (auto f = find_board_lattice(search, cands, &lattice)) return failed(*f);
  std::vector<cv::Point2d> work_pts;
  if (auto f = order_corners(search, lattice, cands, &work_pts)) return failed(*f);
  if (auto f = check_board_ends(search, lattice, cands, work_pts)) return failed(*f);
  std::vector<cv::Point2d> corners;
  double fit_noise = 0.0;
  if (auto f = refine_corners(search, work_pts, &corners, &det.fits, &fit_noise)) return failed(*f);
  double quality = 1.0;
  if (auto f = check_corner_fits(search, det.fits, fit_noise, &quality)) return failed(*f);
  if (auto f = check_regular_grid(search, corners)) return failed(*f);
  det.found = true;
  det.corners = std::move(corners);
  det.quality = quality;
  det.reason.clear();
  at.rank = kRankFound;
  return at;
}

}  // namespace

Detection MarkerDetector::detect(const cv::Mat& image) const {
  if (image.empty()) throw std::invalid_argument("image is empty");
  if (image.type() != CV_8UC3 && image.type() != CV_8UC1) {
    throw std::invalid_argument("image must be 8-bit BGR (3 channels) or 8-bit grey");
  }
  if (image.cols < 16 || image.rows < 16)
    throw std::invalid_argument("image is too small (under 16x16 pixels)");
  const std::vector<Projection> projections = make_projections(image, settings_);
  Attempt best;
  best.rank = -1;
  for (const auto& proj : projections) {
    Attempt a = detect_in_projection(proj, pattern_, settings_);
    if (a.det.found) return a.det;
    if (a.rank > best.rank) best = std::move(a);
  }
  best.det.corners.clear();
  best.det.fits.clear();
  return best.det;
}

}  // namespace naoloop::vision
