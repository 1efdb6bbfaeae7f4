// The metrics of one experiment run, from the trace of the measured torso angle (what the robot's
// inertial board reports, as the report's figures plot it) and the judge's fall flag (ground truth).
//
//   error e(k)      = measured angle - reference, on the experiment's axis (pitch: AngleY, roll: AngleX)
//   peak_torso_rad  = max |e(k)| from the disturbance's start to the end of the run
//   rms_torso_rad   = sqrt(mean e(k)^2) over the same window
//   settle_s        = time from the disturbance's start to the last cycle with |e| > band (0 when the
//                     error never leaves the band); a run that fell has settle_s = the window's length
//                     (the worst a run can score), so medians over runs stay defined.
// Without a disturbance (incline, speed) the window is the whole run after the stand-up.
#pragma once

#include <vector>

namespace naoloop::stability_experiments {

struct RunMetrics {
  bool fell = false;
  double fell_at_s = -1;  // simulated time of the fall (ground truth), -1 if it did not fall
  double peak_torso_rad = 0;
  double settle_s = 0;
  double rms_torso_rad = 0;
  double distance_m = 0;  // torso x in the world at the end (ground truth)
  double heading_change_rad = 0;
};

// error_rad: e(k) for every cycle of the window (cycle_s apart, the first at the window's start);
// window_s: the window's planned length (a run that fell stops early).
RunMetrics metrics_of(const std::vector<double>& error_rad, double cycle_s, double band_rad, bool fell,
                      double window_s);

}  // namespace naoloop::stability_experiments
