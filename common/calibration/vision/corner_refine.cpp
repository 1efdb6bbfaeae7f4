#include "calibration/vision/corner_refine.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace naoloop::vision {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoOverSqrtPi = 1.1283791670955126;
constexpr double kStopMove = 1e-3;  // px: LM stops when the corner moves less and the cost stalls
constexpr double kStopGain = 1e-6;  // relative cost decrease counted as stalled
constexpr double kRecentre = 0.05;  // px: the window is re-centred until the corner moves less

// Parameter layout.
enum : int { kCx, kCy, kPhi1, kPhi2, kS1, kS2, kM, kGx, kGy, kA, kNumParams };
using Params = Eigen::Matrix<double, kNumParams, 1>;
using Jrow = Eigen::Matrix<double, 1, kNumParams>;

struct Sample {
  double x, y, value, weight;
};

std::vector<Sample> window_samples(const cv::Mat& img, const cv::Point2d& centre, double radius,
                                   bool* inside) {
  std::vector<Sample> out;
  const int x0 = static_cast<int>(std::floor(centre.x - radius)),
            x1 = static_cast<int>(std::ceil(centre.x + radius));
  const int y0 = static_cast<int>(std::floor(centre.y - radius)),
            y1 = static_cast<int>(std::ceil(centre.y + radius));
  *inside = x0 >= 0 && y0 >= 0 && x1 < img.cols && y1 < img.rows;
  if (!*inside) return out;
  const double r_flat = 0.6 * radius;
  for (int y = y0; y <= y1; ++y) {
    const float* row = img.ptr<float>(y);
    for (int x = x0; x <= x1; ++x) {
      const double r = std::hypot(x - centre.x, y - centre.y);
      if (r > radius) continue;
      const double w = r <= r_flat ? 1.0 : 0.5 * (1.0 + std::cos(kPi * (r - r_flat) / (radius - r_flat)));
      if (w > 1e-6) out.push_back({static_cast<double>(x), static_cast<double>(y), row[x], w});
    }
  }
  return out;
}

// erf(x) to 1.5e-7 (Abramowitz and Stegun 7.1.26) and exp(-x^2), sharing the exponential.
inline double erf_and_gauss(double x, double* gauss) {
  const double ax = std::abs(x);
  const double g = std::exp(-ax * ax);
  *gauss = g;
  const double t = 1.0 / (1.0 + 0.3275911 * ax);
  const double poly =
      t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429))));
  const double e = 1.0 - poly * g;
  return x < 0 ? -e : e;
}

// The parameters with their line directions' sines and cosines.
struct Model {
  explicit Model(const Params& p)
      : q(p),
        c1(std::cos(p[kPhi1])),
        s1n(std::sin(p[kPhi1])),
        c2(std::cos(p[kPhi2])),
        s2n(std::sin(p[kPhi2])) {}
  const Params& q;
  double c1, s1n, c2, s2n;
};

// Model value at a pixel centre and (optionally) its gradient with respect to the parameters.
double model(const Model& md, const Sample& s, Jrow* j) {
  const Params& q = md.q;
  const double dx = s.x - q[kCx], dy = s.y - q[kCy];
  const double c1 = md.c1, s1n = md.s1n, c2 = md.c2, s2n = md.s2n;
  const double t1 = -s1n * dx + c1 * dy, t2 = -s2n * dx + c2 * dy;
  const double u1 = t1 / q[kS1], u2 = t2 / q[kS2];
  double g1, g2;
  const double e1 = erf_and_gauss(u1, &g1), e2 = erf_and_gauss(u2, &g2);
  const double value = q[kM] + q[kGx] * dx + q[kGy] * dy + q[kA] * e1 * e2;
  if (j != nullptr) {
    const double de1 = kTwoOverSqrtPi * g1 / q[kS1];  // d e1 / d t1
    const double de2 = kTwoOverSqrtPi * g2 / q[kS2];
    const double a = q[kA];
    (*j)[kCx] = -q[kGx] + a * (de1 * s1n * e2 + e1 * de2 * s2n);
    (*j)[kCy] = -q[kGy] + a * (-de1 * c1 * e2 - e1 * de2 * c2);
    (*j)[kPhi1] = a * de1 * (-c1 * dx - s1n * dy) * e2;
    (*j)[kPhi2] = a * e1 * de2 * (-c2 * dx - s2n * dy);
    (*j)[kS1] = -a * de1 * u1 * e2;
    (*j)[kS2] = -a * e1 * de2 * u2;
    (*j)[kM] = 1.0;
    (*j)[kGx] = dx;
    (*j)[kGy] = dy;
    (*j)[kA] = e1 * e2;
  }
  return value;
}

double cost(const Params& q, const std::vector<Sample>& samples) {
  const Model md(q);
  double c = 0.0;
  for (const auto& s : samples) {
    const double r = model(md, s, nullptr) - s.value;
    c += s.weight * r * r;
  }
  return c;
}

// Solves the linear parameters (m, g, A) for fixed geometry.
void solve_linear(Params* q, const std::vector<Sample>& samples) {
  Eigen::Matrix4d n = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  const Model md(*q);
  for (const auto& s : samples) {
    Jrow j;
    model(md, s, &j);
    const Eigen::Vector4d f(1.0, j[kGx], j[kGy], j[kA]);
    n += s.weight * f * f.transpose();
    b += s.weight * f * s.value;
  }
  const Eigen::Vector4d x = n.ldlt().solve(b);
  (*q)[kM] = x[0];
  (*q)[kGx] = x[1];
  (*q)[kGy] = x[2];
  (*q)[kA] = x[3];
}

// Levenberg-Marquardt on a fixed window; returns iterations used.
int levenberg_marquardt(Params* q, const std::vector<Sample>& samples, double radius) {
  double lambda = 1e-3;
  double current = cost(*q, samples);
  int it = 0;
  for (; it < 50; ++it) {
    Eigen::Matrix<double, kNumParams, kNumParams> jtj = Eigen::Matrix<double, kNumParams, kNumParams>::Zero();
    Params jtr = Params::Zero();
    const Model md(*q);
    for (const auto& s : samples) {
      Jrow j;
      const double r = model(md, s, &j) - s.value;
      jtj.noalias() += s.weight * j.transpose() * j;
      jtr.noalias() += s.weight * j.transpose() * r;
    }
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::Matrix<double, kNumParams, kNumParams> a = jtj;
      for (int k = 0; k < kNumParams; ++k) a(k, k) += lambda * std::max(jtj(k, k), 1e-12);
      const Params step = -a.ldlt().solve(jtr);
      Params next = *q + step;
      next[kS1] = std::clamp(next[kS1], 0.1, radius);
      next[kS2] = std::clamp(next[kS2], 0.1, radius);
      const double c = cost(next, samples);
      if (std::isfinite(c) && c <= current) {
        const double move = std::hypot(step[kCx], step[kCy]);
        *q = next;
        improved = true;
        lambda = std::max(lambda * 0.3, 1e-9);
        const double gain = current - c;
        current = c;
        if (move < kStopMove && gain <= kStopGain * (current + 1e-12)) return it + 1;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return it;
}

}  // namespace

XCornerFit fit_x_corner(const cv::Mat& image, const cv::Point2d& init, double phi1_rad, double phi2_rad,
                        double radius_px) {
  CV_Assert(image.type() == CV_32FC1);
  XCornerFit fit;
  Params q;
  q << init.x, init.y, phi1_rad, phi2_rad, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0;
  cv::Point2d centre = init;
  std::vector<Sample> samples;
  bool first = true;
  for (int round = 0; round < 5; ++round) {
    bool inside = false;
    samples = window_samples(image, centre, radius_px, &inside);
    if (!inside || samples.size() < 12) return fit;
    if (first) {
      solve_linear(&q, samples);
      first = false;
    }
    fit.iterations += levenberg_marquardt(&q, samples, radius_px);
    const cv::Point2d c(q[kCx], q[kCy]);
    if (!std::isfinite(c.x) || !std::isfinite(c.y) ||
        std::hypot(c.x - init.x, c.y - init.y) > 0.5 * radius_px) {
      return fit;
    }
    const double moved = std::hypot(c.x - centre.x, c.y - centre.y);
    centre = c;
    if (moved < kRecentre) break;
  }
  double wsum = 0.0;
  for (const auto& s : samples) wsum += s.weight;
  fit.position_px = {q[kCx], q[kCy]};
  fit.phi1_rad = q[kPhi1];
  fit.phi2_rad = q[kPhi2];
  fit.blur1_px = q[kS1];
  fit.blur2_px = q[kS2];
  fit.contrast = 2.0 * std::abs(q[kA]);
  fit.residual_rms = std::sqrt(cost(q, samples) / std::max(wsum, 1e-12));
  // Misfit per angular sector: something covering part of the window shows up in one sector.
  double sec_sq[8] = {0}, sec_w[8] = {0};
  const Model md(q);
  for (const auto& s : samples) {
    const double dx = s.x - q[kCx], dy = s.y - q[kCy];
    if (dx * dx + dy * dy < 1.0) continue;
    const double ang = std::atan2(dy, dx) + kPi;
    const int k = std::min(7, static_cast<int>(ang / (2.0 * kPi) * 8.0));
    const double r = model(md, s, nullptr) - s.value;
    sec_sq[k] += s.weight * r * r;
    sec_w[k] += s.weight;
  }
  for (int k = 0; k < 8; ++k) {
    if (sec_w[k] > 0.0) fit.max_sector_rms = std::max(fit.max_sector_rms, std::sqrt(sec_sq[k] / sec_w[k]));
  }
  fit.pixels = static_cast<int>(samples.size());
  fit.ok = fit.contrast > 0.0 && q[kS1] < radius_px && q[kS2] < radius_px;
  return fit;
}

}  // namespace naoloop::vision
