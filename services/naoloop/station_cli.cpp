#include "station_cli.h"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <stdexcept>

namespace naoloop::cli {

std::vector<planning::PlannedPose> load_pose_plan(const calibration::CalibrationSetup& setup,
                                                  const std::string& pose_file) {
  const auto poses = planning::read_pose_file(pose_file);
  std::vector<planning::PlannedPose> plan;
  std::string problems;
  kinematics::FeetPlacement feet;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    plan.push_back(planning::plan_pose(setup, feet, poses[i]));
    for (const auto& p : plan.back().problems) problems += "\n  pose " + std::to_string(i) + ": " + p;
  }
  if (!problems.empty()) throw std::invalid_argument(pose_file + " has poses the robot cannot take:" + problems);
  return plan;
}

void print_result_table(std::ostream& out, const msg::CalibrationOffsets& result, const std::vector<double>* truth_rad) {
  constexpr double kDeg = 180.0 / M_PI;
  out << std::left << std::setw(20) << "PARAMETER" << std::right << std::setw(13) << "ESTIMATE deg" << std::setw(10)
      << "STD deg";
  if (truth_rad != nullptr) out << std::setw(11) << "TRUE deg" << std::setw(11) << "ERROR deg" << std::setw(9) << "ERR/STD";
  out << "\n";
  const auto& params = result.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    out << std::left << std::setw(20) << params[i].name() << std::right << std::fixed << std::setprecision(3)
        << std::setw(13) << params[i].value_rad() * kDeg << std::setw(10) << params[i].stddev_rad() * kDeg;
    if (truth_rad != nullptr && i < truth_rad->size()) {
      const double error = params[i].value_rad() - (*truth_rad)[i];
      out << std::setw(11) << (*truth_rad)[i] * kDeg << std::setw(11) << error * kDeg << std::setw(9)
          << std::setprecision(2) << (params[i].stddev_rad() > 0 ? std::abs(error) / params[i].stddev_rad() : 0.0);
    }
    out << "\n";
  }
  out << std::setprecision(3) << "reprojection rms " << result.rms_reprojection_px() << " px, max "
      << result.max_reprojection_px() << " px, " << result.samples() << " samples; verdict: " << result.verdict()
      << "\n";
}

}  // namespace naoloop::cli
