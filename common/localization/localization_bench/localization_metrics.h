// The judge: figures of a method's runs against the truth (FrameRecord, localization_run.h).
//
//   tracking   over every frame from skip_s on: position error |estimate - truth| (m), heading error
//              |wrap(theta_est - theta_true)| (deg): RMSE and nearest-rank 95th percentile; NEES, the
//              mean of e^T P^-1 e with e = (dx, dy, dtheta) and P the estimate's covariance (3 for a
//              consistent filter);
//   kidnap     per kidnap, the time until the estimate is back within 0.3 m and 10 deg of the truth
//              and stays there for 1 s (not back before the next kidnap or the end: counted at the
//              time it had, and not among `recovered`); median and 95th percentile;
//   false jumps  frames where the estimate moves more than 0.5 m or 30 deg from the previous frame's
//              without a kidnap, and lands more than 0.5 m or 30 deg from the truth;
//   side       the share of frames (from skip_s on) whose estimate is nearer the true pose than the
//              true pose's mirror image (the other half, turned round).
#pragma once

#include <vector>

#include "localization/localization_bench/localization_run.h"

namespace naoloop::localization_bench {

struct TrackingFigures {
  double position_rmse_m = 0.0;
  double position_p95_m = 0.0;
  double heading_rmse_deg = 0.0;
  double heading_p95_deg = 0.0;
  double nees = 0.0;
  int frames = 0;
};

struct KidnapFigures {
  double recovery_median_s = 0.0;
  double recovery_p95_s = 0.0;
  int false_jumps = 0;
  int kidnaps = 0;
  int recovered = 0;
};

using RunFrames = std::vector<FrameRecord>;

// The nearest-rank quantile (q in [0, 1]) of `values`; 0 when empty.
double nearest_rank(std::vector<double> values, double q);

TrackingFigures tracking_figures(const std::vector<const RunFrames*>& runs, double skip_s);
// Recovery times of every kidnap of `runs` (kidnaps and recovered counted in `figures`), and the
// false jumps of `jump_runs`.
KidnapFigures kidnap_figures(const std::vector<const RunFrames*>& kidnap_runs,
                             const std::vector<const RunFrames*>& jump_runs);
int false_jumps(const RunFrames& run);
double side_correct_share(const std::vector<const RunFrames*>& runs, double skip_s);

}  // namespace naoloop::localization_bench
