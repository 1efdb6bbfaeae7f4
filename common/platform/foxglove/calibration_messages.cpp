#include "platform/foxglove/calibration_messages.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "platform/dds/json_codec.h"
#include "platform/foxglove/json_text.h"
#include "platform/foxglove/json_time.h"

namespace naoloop::foxglove {
namespace {

using nlohmann::json;

constexpr double kDegPerRad = 180.0 / M_PI;
// foxglove.Log levels.
constexpr int kLogInfo = 2, kLogWarning = 3;

}  // namespace

std::string progress_json(const msg::CalibrationStatus& status) {
  const double progress = status.samples_total() > 0
                              ? std::min(1.0, double(status.samples_done()) / status.samples_total())
                              : 0.0;
  return json_text(json{{"timestamp", json_time(status.stamp_ns())},
                        {"robot_id", status.robot_id()},
                        {"session_id", status.session_id()},
                        {"source", status.source()},
                        {"state", dds::to_json(status)["state"]},
                        {"samples_done", status.samples_done()},
                        {"samples_total", status.samples_total()},
                        {"progress", progress},
                        {"message", status.message()}});
}

std::string log_json(const msg::CalibrationStatus& status) {
  if (status.message().empty()) return {};
  const bool bad = status.state() == msg::STATE_FAILED || status.state() == msg::STATE_ABORTED;
  return json_text(json{{"timestamp", json_time(status.stamp_ns())},
                        {"level", bad ? kLogWarning : kLogInfo},
                        {"message", status.message()},
                        {"name", status.robot_id() + "/" + status.source()},
                        {"file", ""},
                        {"line", 0}});
}

std::string residuals_json(const msg::CalibrationOffsets& result) {
  json parameters = json::array();
  for (const auto& p : result.parameters()) {
    parameters.push_back({{"name", p.name()},
                          {"value_deg", p.value_rad() * kDegPerRad},
                          {"stddev_deg", p.stddev_rad() * kDegPerRad}});
  }
  return json_text(json{{"timestamp", json_time(result.stamp_ns())},
                        {"robot_id", result.robot_id()},
                        {"session_id", result.session_id()},
                        {"version", result.version()},
                        {"rms_reprojection_px", result.rms_reprojection_px()},
                        {"max_reprojection_px", result.max_reprojection_px()},
                        {"samples", result.samples()},
                        {"accepted", result.accepted()},
                        {"verdict", result.verdict()},
                        {"parameters", std::move(parameters)}});
}

}  // namespace naoloop::foxglove
