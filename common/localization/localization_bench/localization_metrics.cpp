#include "localization/localization_bench/localization_metrics.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace naoloop::localization_bench {
namespace {

constexpr double kRecoveredM = 0.3;
constexpr double kRecoveredRad = 10.0 * field::kPi / 180;
constexpr double kRecoveredHoldS = 1.0;
constexpr double kJumpM = 0.5;
constexpr double kJumpRad = 30.0 * field::kPi / 180;

double position_error(const FrameRecord& r) {
  return (r.estimate.position_m() - r.truth.position_m()).norm();
}
double heading_error(const FrameRecord& r) {
  return std::abs(field::wrap_angle_rad(r.estimate.theta_rad - r.truth.theta_rad));
}
bool within(const FrameRecord& r) {
  return position_error(r) <= kRecoveredM && heading_error(r) <= kRecoveredRad;
}

}  // namespace

double nearest_rank(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto n = values.size();
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
  return values[std::min(n - 1, rank == 0 ? 0 : rank - 1)];
}

TrackingFigures tracking_figures(const std::vector<const RunFrames*>& runs, double skip_s) {
  TrackingFigures f;
  std::vector<double> position, heading;
  double nees = 0.0;
  for (const RunFrames* run : runs) {
    for (const FrameRecord& r : *run) {
      if (r.t_s < skip_s) continue;
      position.push_back(position_error(r));
      const double dtheta = field::wrap_angle_rad(r.estimate.theta_rad - r.truth.theta_rad);
      heading.push_back(std::abs(dtheta) * 180 / field::kPi);
      const Eigen::Vector3d e(r.estimate.x_m - r.truth.x_m, r.estimate.y_m - r.truth.y_m, dtheta);
      const Eigen::Matrix3d p = r.covariance + 1e-12 * Eigen::Matrix3d::Identity();
      nees += e.dot(p.inverse() * e);
    }
  }
  f.frames = static_cast<int>(position.size());
  if (position.empty()) return f;
  const auto rms = [](const std::vector<double>& v) {
    double s = 0.0;
    for (const double x : v) s += x * x;
    return std::sqrt(s / static_cast<double>(v.size()));
  };
  f.position_rmse_m = rms(position);
  f.heading_rmse_deg = rms(heading);
  f.position_p95_m = nearest_rank(position, 0.95);
  f.heading_p95_deg = nearest_rank(heading, 0.95);
  f.nees = nees / static_cast<double>(position.size());
  return f;
}

int false_jumps(const RunFrames& run) {
  int jumps = 0;
  for (std::size_t i = 1; i < run.size(); ++i) {
    if (run[i].kidnapped) continue;
    const double moved = (run[i].estimate.position_m() - run[i - 1].estimate.position_m()).norm();
    const double turned =
        std::abs(field::wrap_angle_rad(run[i].estimate.theta_rad - run[i - 1].estimate.theta_rad));
    if ((moved > kJumpM || turned > kJumpRad) &&
        (position_error(run[i]) > kJumpM || heading_error(run[i]) > kJumpRad)) {
      ++jumps;
    }
  }
  return jumps;
}

KidnapFigures kidnap_figures(const std::vector<const RunFrames*>& kidnap_runs,
                             const std::vector<const RunFrames*>& jump_runs) {
  KidnapFigures f;
  std::vector<double> times;
  for (const RunFrames* run : kidnap_runs) {
    for (std::size_t k = 0; k < run->size(); ++k) {
      if (!(*run)[k].kidnapped) continue;
      ++f.kidnaps;
      const double t0 = (*run)[k].t_s;
      double back_at = -1.0;
      double recovered_s = -1.0;
      std::size_t i = k;
      for (; i < run->size() && (i == k || !(*run)[i].kidnapped); ++i) {
        const FrameRecord& r = (*run)[i];
        if (!within(r)) {
          back_at = -1.0;
          continue;
        }
        if (back_at < 0.0) back_at = r.t_s;
        if (r.t_s - back_at >= kRecoveredHoldS - 1e-9) {
          recovered_s = back_at - t0;
          break;
        }
      }
      if (recovered_s >= 0.0) {
        ++f.recovered;
        times.push_back(recovered_s);
      } else {
        times.push_back((*run)[std::min(i, run->size() - 1)].t_s - t0);
      }
    }
  }
  f.recovery_median_s = nearest_rank(times, 0.5);
  f.recovery_p95_s = nearest_rank(times, 0.95);
  for (const RunFrames* run : jump_runs) f.false_jumps += false_jumps(*run);
  return f;
}

double side_correct_share(const std::vector<const RunFrames*>& runs, double skip_s) {
  int frames = 0, correct = 0;
  for (const RunFrames* run : runs) {
    for (const FrameRecord& r : *run) {
      if (r.t_s < skip_s) continue;
      ++frames;
      const double to_truth = (r.estimate.position_m() - r.truth.position_m()).norm();
      const double to_mirror = (r.estimate.position_m() - r.truth.mirrored().position_m()).norm();
      if (to_truth <= to_mirror) ++correct;
    }
  }
  return frames == 0 ? 1.0 : static_cast<double>(correct) / frames;
}

}  // namespace naoloop::localization_bench
