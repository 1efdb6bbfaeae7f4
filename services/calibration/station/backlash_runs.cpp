#include "calibration/station/backlash_runs.h"

#include <cmath>
#include <iomanip>
#include <ostream>

#include "calibration/core/settings.h"
#include "calibration/core/task_accuracy.h"
#include "calibration/pose_planning/backlash_benchmark.h"
#include "calibration/pose_planning/backlash_planner.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::station {
namespace {

constexpr double kDeg = 180.0 / M_PI;

}  // namespace

std::vector<pose_planning::PlannedPose> plan_with_backlash(
    const calibration::CalibrationSetup& setup, const std::vector<pose_planning::PlannedPose>& plan,
    std::ostream& out) {
  const calibration::CalibrationSettings settings = calibration::load_default_settings();
  const calibration::BacklashSettings backlash = calibration::default_backlash_settings();
  std::vector<pose_planning::CalibrationPose> poses;
  for (const auto& p : plan) poses.push_back(p.pose);
  const pose_planning::BacklashPlan revisits =
      pose_planning::plan_backlash_revisits(setup, settings, backlash, poses, backlash.extra_poses);
  out << "backlash: " << revisits.revisits.size() << " of " << plan.size()
      << " poses revisited with every joint approaching from above; play observable (Cramer-Rao bound):";
  int observable = 0;
  for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
    if (!revisits.observable[k]) continue;
    ++observable;
    out << " " << calibration::kParamNames[calibration::kBacklashJointParams[k]] << " " << std::fixed
        << std::setprecision(3) << revisits.bound_rad[k] * kDeg;
  }
  out << " deg (" << observable << " of " << calibration::kNumBacklashJoints << " joints";
  if (!revisits.observable_after.empty()) {
    out << "; after 1.." << revisits.observable_after.size() << " revisits:";
    for (int n : revisits.observable_after) out << " " << n;
  }
  out << ")\n";
  return pose_planning::with_backlash_revisits(plan, revisits);
}

nlohmann::ordered_json backlash_json(const msg::CalibrationOffsets& result,
                                     const calibration::BacklashVector& truth) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
    for (const auto& p : result.parameters()) {
      if (p.name() != calibration::backlash_param_name(k)) continue;
      list.push_back({{"joint", calibration::kParamNames[calibration::kBacklashJointParams[k]]},
                      {"true_deg", truth[k] * kDeg},
                      {"estimated_deg", p.value_rad() * kDeg},
                      {"sigma_deg", p.stddev_rad() * kDeg}});
    }
  }
  return list;
}

nlohmann::ordered_json run_backlash_bench(const calibration::CalibrationSetup& setup,
                                          const calibration::CalibrationSettings& settings,
                                          const std::vector<pose_planning::CalibrationPose>& poses,
                                          double backlash_rad, int trials, unsigned seed, double noise_px,
                                          double joint_noise_rad, double target_efficiency, std::ostream& out,
                                          bool& ok) {
  const calibration::BacklashSettings backlash = calibration::default_backlash_settings();
  pose_planning::BacklashBenchmarkOptions o;
  o.trials = trials;
  o.seed = seed;
  o.noise_px = noise_px;
  o.joint_noise_rad = joint_noise_rad;
  o.backlash_rad = backlash_rad;
  o.extra_poses = backlash.extra_poses;
  const pose_planning::BacklashBenchmarkResult r =
      pose_planning::run_backlash_benchmark(setup, settings, backlash, poses, o);
  out << "\nmeasured backlash (--measure-backlash sessions): " << r.poses << " poses from below + "
      << r.revisits << " revisits from above, play per joint " << backlash_rad * kDeg << " deg x (1 +- "
      << o.spread << "), " << r.trials_used << "/" << trials << " trials\n";
  out << std::left << std::setw(20) << "parameter" << std::right << std::setw(10) << "crlb_deg"
      << std::setw(10) << "rms_deg" << std::setw(8) << "ratio"
      << "\n";
  nlohmann::ordered_json offsets = nlohmann::ordered_json::array(), plays = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    out << std::left << std::setw(20) << calibration::kParamNames[r.params[i]] << std::right << std::fixed
        << std::setprecision(4) << std::setw(10) << r.offset_bound_rad[i] * kDeg << std::setw(10)
        << r.offset_rms_rad[i] * kDeg << std::setprecision(2) << std::setw(8)
        << r.offset_rms_rad[i] / r.offset_bound_rad[i] << "\n";
    offsets.push_back({{"name", calibration::kParamNames[r.params[i]]},
                       {"crlb_deg", r.offset_bound_rad[i] * kDeg},
                       {"rms_error_deg", r.offset_rms_rad[i] * kDeg}});
  }
  for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
    const std::string name = calibration::backlash_param_name(k);
    if (!r.observable[k]) {
      out << std::left << std::setw(20) << name << std::right << "  not observable\n";
      continue;
    }
    out << std::left << std::setw(20) << name << std::right << std::fixed << std::setprecision(4)
        << std::setw(10) << r.play_bound_rad[k] * kDeg << std::setw(10) << r.play_rms_rad[k] * kDeg
        << std::setprecision(2) << std::setw(8) << r.play_rms_rad[k] / r.play_bound_rad[k] << "\n";
    plays.push_back({{"joint", calibration::kParamNames[calibration::kBacklashJointParams[k]]},
                     {"crlb_deg", r.play_bound_rad[k] * kDeg},
                     {"rms_error_deg", r.play_rms_rad[k] * kDeg}});
  }
  ok =
      r.trials_used > 0 && r.offset_efficiency <= target_efficiency && r.play_efficiency <= target_efficiency;
  out << std::setprecision(2) << "efficiency (max rms / bound): offsets " << r.offset_efficiency << ", plays "
      << r.play_efficiency << " (target <= " << target_efficiency << (ok ? ", met" : ", MISSED")
      << "); top camera ground error in the working state " << std::setprecision(1) << r.ground_rms_m[0] * 1e3
      << " mm at 1 m, " << r.ground_rms_m[1] * 1e3 << " mm at 3 m (RMS); mean solve " << r.mean_solve_ms
      << " ms\n";
  return {{"poses", r.poses},
          {"revisits", r.revisits},
          {"trials", r.trials_used},
          {"backlash_deg", backlash_rad * kDeg},
          {"offsets", offsets},
          {"backlash", plays},
          {"offset_efficiency", r.offset_efficiency},
          {"backlash_efficiency", r.play_efficiency},
          {"ground_error_mm", {{"1m", r.ground_rms_m[0] * 1e3}, {"3m", r.ground_rms_m[1] * 1e3}}},
          {"mean_solve_ms", r.mean_solve_ms}};
}

}  // namespace naoloop::station
