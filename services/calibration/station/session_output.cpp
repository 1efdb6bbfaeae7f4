#include "calibration/station/session_output.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <stdexcept>

#include "calibration/core/backlash.h"
#include "calibration/station/session_store.h"
#include "platform/util/input_error.h"

namespace naoloop::station {

std::vector<pose_planning::PlannedPose> load_pose_plan(const calibration::CalibrationSetup& setup,
                                                       const std::string& pose_file) {
  const auto poses = pose_planning::read_pose_file(pose_file);
  std::vector<pose_planning::PlannedPose> plan;
  std::string problems;
  kinematics::FeetPlacement feet;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    plan.push_back(pose_planning::plan_pose(setup, feet, poses[i]));
    for (const auto& p : plan.back().problems) problems += "\n  pose " + std::to_string(i) + ": " + p;
  }
  if (!problems.empty())
    throw std::invalid_argument(pose_file + " has poses the robot cannot take:" + problems);
  return plan;
}

void print_result_table(std::ostream& out, const msg::CalibrationOffsets& result,
                        const std::vector<double>* truth_rad) {
  constexpr double kDeg = 180.0 / M_PI;
  out << std::left << std::setw(20) << "PARAMETER" << std::right << std::setw(13) << "ESTIMATE deg"
      << std::setw(10) << "STD deg";
  if (truth_rad != nullptr)
    out << std::setw(11) << "TRUE deg" << std::setw(11) << "ERROR deg" << std::setw(9) << "ERR/STD";
  out << "\n";
  const auto& params = result.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].name().rfind(calibration::kBacklashPrefix, 0) == 0) continue;  // print_backlash_table()
    out << std::left << std::setw(20) << params[i].name() << std::right << std::fixed << std::setprecision(3)
        << std::setw(13) << params[i].value_rad() * kDeg << std::setw(10) << params[i].stddev_rad() * kDeg;
    if (truth_rad != nullptr && i < truth_rad->size()) {
      const double error = params[i].value_rad() - (*truth_rad)[i];
      out << std::setw(11) << (*truth_rad)[i] * kDeg << std::setw(11) << error * kDeg << std::setw(9)
          << std::setprecision(2)
          << (params[i].stddev_rad() > 0 ? std::abs(error) / params[i].stddev_rad() : 0.0);
    }
    out << "\n";
  }
  out << std::setprecision(3) << "reprojection rms " << result.rms_reprojection_px() << " px, max "
      << result.max_reprojection_px() << " px, " << result.samples()
      << " samples; verdict: " << result.verdict() << "\n";
}

calibration::BacklashReport backlash_from_message(const msg::CalibrationOffsets& m, double threshold_rad) {
  calibration::BacklashReport b;
  b.wear_threshold_rad = threshold_rad;
  b.std_rad.fill(std::nan(""));
  for (const auto& p : m.parameters()) {
    for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
      if (p.name() != calibration::backlash_param_name(k)) continue;
      b.estimated = true;
      b.observable[k] = true;
      b.value_rad[k] = p.value_rad();
      b.std_rad[k] = p.stddev_rad();
      if (calibration::is_worn(p.value_rad(), p.stddev_rad(), threshold_rad)) b.worn.push_back(k);
    }
  }
  return b;
}

void print_backlash_table(std::ostream& out, const msg::CalibrationOffsets& result, double threshold_rad,
                          const calibration::BacklashVector* truth_rad) {
  const calibration::BacklashReport b = backlash_from_message(result, threshold_rad);
  if (!b.estimated) return;
  constexpr double kDeg = 180.0 / M_PI;
  out << "joint play (backlash half-width; worn above " << std::fixed << std::setprecision(2)
      << threshold_rad * kDeg << " deg)\n"
      << std::left << std::setw(20) << "JOINT" << std::right << std::setw(10) << "PLAY deg" << std::setw(10)
      << "STD deg";
  if (truth_rad) out << std::setw(10) << "TRUE deg" << std::setw(9) << "ERR/STD";
  out << "  STATE\n";
  for (int k = 0; k < calibration::kNumBacklashJoints; ++k) {
    out << std::left << std::setw(20) << calibration::kParamNames[calibration::kBacklashJointParams[k]]
        << std::right;
    if (!b.observable[k]) {
      out << "  not observable with these samples\n";
      continue;
    }
    out << std::setprecision(3) << std::setw(10) << b.value_rad[k] * kDeg << std::setw(10)
        << b.std_rad[k] * kDeg;
    if (truth_rad) {
      out << std::setw(10) << (*truth_rad)[k] * kDeg << std::setw(9) << std::setprecision(2)
          << (b.std_rad[k] > 0 ? std::abs(b.value_rad[k] - (*truth_rad)[k]) / b.std_rad[k] : 0.0);
    }
    out << (calibration::is_worn(b.value_rad[k], b.std_rad[k], threshold_rad) ? "  WORN: replace"
            : b.value_rad[k] > threshold_rad                                  ? "  check again"
                                                                              : "  ok")
        << "\n";
  }
}

calibration::CalibrationResult result_from_message(const msg::CalibrationOffsets& m) {
  calibration::CalibrationResult r;
  r.robot_id = m.robot_id();
  r.enabled.fill(false);
  r.std_rad.fill(std::nan(""));
  for (const auto& p : m.parameters()) {
    const auto index = calibration::param_from_name(p.name());
    if (!index) continue;
    r.enabled[*index] = true;
    r.estimate_rad[*index] = p.value_rad();
    r.std_rad[*index] = p.stddev_rad();
  }
  r.backlash = backlash_from_message(m, calibration::default_backlash_settings().wear_threshold_rad);
  r.rms_px = m.rms_reprojection_px();
  r.max_px = m.max_reprojection_px();
  r.converged = m.accepted();
  r.verdict.accepted = m.accepted();
  if (!m.accepted()) {
    const std::string& text = m.verdict();
    std::size_t from = 0;
    while (from <= text.size()) {
      const std::size_t to = std::min(text.find("; ", from), text.size());
      if (to > from) r.verdict.reasons.push_back(text.substr(from, to - from));
      from = to + 2;
    }
  }
  return r;
}

report::ReportFigures write_session_report(const std::string& dir, const calibration::CalibrationSetup& setup,
                                           const station::SessionOutcome& outcome,
                                           const std::string& robot_id, report::ReportOptions options) {
  const station::SessionStore store(outcome.station_dir, robot_id, outcome.session_id);
  const calibration::SampleSet samples = store.sample_set();
  // A damaged stored image is drawn as missing, never as half an image; the report and stderr say
  // which file and what is wrong, and the rest of the report (the calibration is done) is written.
  std::vector<cv::Mat> images;
  std::vector<std::string> damaged;
  for (const auto& [index, sample] : store.samples()) {
    try {
      images.push_back(store.image(index));
    } catch (const util::InputError& e) {
      images.emplace_back();
      damaged.push_back(std::string("image of sample ") + std::to_string(index) + " not drawn: " + e.what());
      std::cerr << "report: " << damaged.back() << "\n";
    }
  }
  options.robot_id = robot_id;
  options.session_id = outcome.session_id;
  options.before_label = outcome.before_label;
  options.feet = calibration::load_default_settings().feet;  // as the solver service uses them by default
  if (options.title == report::ReportOptions{}.title) options.title = "Calibration report: " + robot_id;
  options.notes.push_back("samples and images from " + store.dir());
  options.notes.insert(options.notes.end(), damaged.begin(), damaged.end());
  return report::write_calibration_report(dir, setup, samples, images, outcome.before_rad,
                                          result_from_message(outcome.result), options);
}

}  // namespace naoloop::station
