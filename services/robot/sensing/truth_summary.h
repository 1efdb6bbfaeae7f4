// The test rig's ground truth of a physics run, written at exit to --truth-out (and nowhere else: it
// is never published, and no controller reads it).
//
// JSON: model_mass_kg, seed, cycle_s, floor_pitch_deg, cycles, fell, fall_time_s (null if it did not
// fall), torso_start_m / torso_end_m (torso origin in the world frame: x forward along the initial
// heading, z up, origin on the floor under the initial torso), distance_m (forward over the ground:
// world x travelled, along the slope of an inclined floor), lateral_m, and samples every
// `decimation` cycles: t_s, cycle, x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad (torso in world),
// left_sole_m, right_sole_m (sole heights above the floor), fallen.
// No wall-clock value goes in: two lockstep runs with one seed write identical files.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace naoloop::sensing {

struct TruthSample {
  double time_s = 0;
  std::uint64_t cycle = 0;
  Eigen::Isometry3d torso_in_world = Eigen::Isometry3d::Identity();
  double left_sole_height_m = 0, right_sole_height_m = 0;
  bool fallen = false;
};

class TruthSummary {
 public:
  TruthSummary(double model_mass_kg, std::uint64_t seed, double cycle_s, double floor_pitch_deg,
               int decimation);
  void add(const TruthSample& sample);
  bool fell() const { return fall_time_s_.has_value(); }
  nlohmann::ordered_json to_json() const;
  // Written atomically (a temporary file renamed).
  void write(const std::string& path) const;

 private:
  double model_mass_kg_, cycle_s_, floor_pitch_deg_;
  std::uint64_t seed_;
  int decimation_;
  std::uint64_t cycles_ = 0;
  std::optional<TruthSample> first_, last_;
  std::optional<double> fall_time_s_;
  nlohmann::ordered_json samples_ = nlohmann::ordered_json::array();
};

}  // namespace naoloop::sensing
