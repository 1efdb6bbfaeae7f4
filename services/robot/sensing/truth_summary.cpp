#include "robot/sensing/truth_summary.h"

#include <cmath>

#include "calibration/offsets/robot_offsets.h"

namespace naoloop::sensing {
namespace {

nlohmann::ordered_json position(const TruthSample& s) {
  const Eigen::Vector3d p = s.torso_in_world.translation();
  return {p.x(), p.y(), p.z()};
}

// Roll, pitch, yaw (x-y-z fixed axes: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Vector3d rpy(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
          std::atan2(r(1, 0), r(0, 0))};
}

}  // namespace

TruthSummary::TruthSummary(double model_mass_kg, std::uint64_t seed, double cycle_s, double floor_pitch_deg,
                           int decimation)
    : model_mass_kg_(model_mass_kg),
      cycle_s_(cycle_s),
      floor_pitch_deg_(floor_pitch_deg),
      seed_(seed),
      decimation_(decimation < 1 ? 1 : decimation) {}

void TruthSummary::add(const TruthSample& sample) {
  if (!first_) first_ = sample;
  last_ = sample;
  ++cycles_;
  if (sample.fallen && !fall_time_s_) fall_time_s_ = sample.time_s;
  if (sample.cycle % static_cast<std::uint64_t>(decimation_) == 0) {
    const Eigen::Vector3d p = sample.torso_in_world.translation();
    const Eigen::Vector3d a = rpy(sample.torso_in_world.rotation());
    samples_.push_back({{"t_s", sample.time_s},
                        {"cycle", sample.cycle},
                        {"x_m", p.x()},
                        {"y_m", p.y()},
                        {"z_m", p.z()},
                        {"roll_rad", a.x()},
                        {"pitch_rad", a.y()},
                        {"yaw_rad", a.z()},
                        {"left_sole_m", sample.left_sole_height_m},
                        {"right_sole_m", sample.right_sole_height_m},
                        {"fallen", sample.fallen}});
  }
}

nlohmann::ordered_json TruthSummary::to_json() const {
  nlohmann::ordered_json doc = {{"model_mass_kg", model_mass_kg_},
                                {"seed", seed_},
                                {"cycle_s", cycle_s_},
                                {"floor_pitch_deg", floor_pitch_deg_},
                                {"cycles", cycles_},
                                {"fell", fell()},
                                {"fall_time_s", nullptr}};
  if (fall_time_s_) doc["fall_time_s"] = *fall_time_s_;
  if (first_ && last_) {
    const Eigen::Vector3d d = last_->torso_in_world.translation() - first_->torso_in_world.translation();
    doc["torso_start_m"] = position(*first_);
    doc["torso_end_m"] = position(*last_);
    doc["distance_m"] = d.x() / std::cos(floor_pitch_deg_ * M_PI / 180.0);
    doc["lateral_m"] = d.y();
    doc["seconds"] = last_->time_s;
  }
  doc["sample_every_cycles"] = decimation_;
  doc["samples"] = samples_;
  return doc;
}

void TruthSummary::write(const std::string& path) const {
  offsets::write_atomically(path, to_json().dump(1) + "\n");
}

}  // namespace naoloop::sensing
