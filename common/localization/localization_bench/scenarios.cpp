#include "localization/localization_bench/scenarios.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "localization/amcl/amcl.h"

namespace naoloop::localization_bench {
namespace {

using field::FieldPose;
using field::kPi;

// A game-like tour: out of our half along the right, through the centre circle, into the opponent
// penalty area, back along the left and into our penalty area.
std::vector<FieldPose> game_path() {
  return {{-2.6, -1.8, 0.6}, {-0.8, -0.6, 0.2},  {0.9, 0.4, 0.0},  {2.6, 1.0, -0.3},
          {3.3, -0.4, -1.6}, {2.0, -2.0, 3.0},   {0.2, -1.2, 2.6}, {-1.4, 1.4, 2.4},
          {-3.3, 1.0, -1.6}, {-3.6, -0.8, -0.8}, {-2.2, -2.2, 0.3}};
}

percept_sim::WalkScript walk(const std::string& name, const FieldPose& start, double duration_s) {
  percept_sim::WalkScript s;
  s.name = name;
  s.start = start;
  s.waypoints = game_path();
  s.duration_s = duration_s;
  return s;
}

FieldPose kidnap_destination(const field::FieldDimensions& f, const FieldPose& from, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double distance = 1.5 + 1.0 * u(rng);
    const double direction = 2 * kPi * u(rng);
    const FieldPose to{from.x_m + distance * std::cos(direction), from.y_m + distance * std::sin(direction),
                       field::wrap_angle_rad(from.theta_rad + (kPi / 2) * (2 * u(rng) - 1))};
    if (std::abs(to.x_m) < f.half_length_m() - 0.3 && std::abs(to.y_m) < f.half_width_m() - 0.3) return to;
  }
  return {0.0, 0.0, from.theta_rad};
}

}  // namespace

ScenarioDurations quick_durations() { return {25.0, 30.0, 1, 15.0}; }

std::vector<Scenario> benchmark_scenarios(const field::FieldDimensions& field, const ScenarioDurations& d,
                                          std::uint64_t seed) {
  const std::vector<FieldPose> reentry = amcl::penalty_reentry_poses(field);  // left, right
  std::vector<Scenario> out;
  out.push_back({"walk", walk("walk", reentry[1], d.walk_s), Start::kKnownPose});

  Scenario kidnap{"kidnap", walk("kidnap", reentry[1], d.kidnap_s), Start::kKnownPose};
  std::mt19937_64 rng(seed * 7919 + 17);
  for (int k = 1; k <= d.kidnaps; ++k) {
    const double t = d.kidnap_s * k / (d.kidnaps + 1);
    // Where the robot is when it is picked up: the walk so far, kidnaps before included.
    const std::vector<percept_sim::TruthSample> so_far = percept_sim::simulate_walk(kidnap.script);
    const auto at =
        std::min(so_far.size() - 1, static_cast<std::size_t>(std::lround(t / kidnap.script.dt_s)));
    kidnap.script.kidnaps.push_back({t, kidnap_destination(field, so_far[at].pose, rng)});
  }
  out.push_back(kidnap);

  percept_sim::WalkScript mirrored = walk("mirrored_start", reentry[0], d.mirrored_s);
  std::rotate(mirrored.waypoints.begin(), mirrored.waypoints.begin() + 7, mirrored.waypoints.end());
  out.push_back({"mirrored_start", mirrored, Start::kPenaltyReentry});
  return out;
}

}  // namespace naoloop::localization_bench
