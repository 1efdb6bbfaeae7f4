#include "calibration/core/stage_report.h"

namespace naoloop::calibration {

StageReport stage_report(const std::string& name, int start, const ceres::Solver::Summary& summary) {
  StageReport report;
  report.name = name;
  report.start = start;
  report.termination = ceres::TerminationTypeToString(summary.termination_type);
  report.usable = summary.IsSolutionUsable();
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  report.initial_cost = summary.initial_cost;
  report.final_cost = summary.final_cost;
  report.time_s = summary.total_time_in_seconds;
  report.brief_report = summary.BriefReport();
  return report;
}

}  // namespace naoloop::calibration
