// The benchmark's scripted walks (field frame, field/README.md) and how each run starts the filter.
//   walk           a game-like path over both halves from our right re-entry pose; the filter starts
//                  at the known start (the initial-pose hook)
//   kidnap         the same path; the robot is carried 1.5-2.5 m with a turn of up to 90 deg (drawn by
//                  the seed) at fixed times, without its odometry knowing
//   mirrored_start the robot enters from our LEFT re-entry pose; the filter starts from both re-entry
//                  poses of our half (the penalty hook), which the field's point symmetry maps onto
//                  the opponent half: it must pick the right one and stay on our half
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "localization/field/field_dimensions.h"
#include "localization/percept_sim/scripted_walk.h"

namespace naoloop::localization_bench {

enum class Start { kKnownPose, kPenaltyReentry };

struct Scenario {
  std::string name;
  percept_sim::WalkScript script;
  Start start = Start::kKnownPose;
};

struct ScenarioDurations {
  double walk_s = 90.0;
  double kidnap_s = 60.0;
  int kidnaps = 2;
  double mirrored_s = 30.0;
};
ScenarioDurations quick_durations();  // 25 s, 30 s with 1 kidnap, 15 s

// The three scenarios for a seed (the kidnaps' destinations depend on it).
std::vector<Scenario> benchmark_scenarios(const field::FieldDimensions& field,
                                          const ScenarioDurations& durations, std::uint64_t seed);

}  // namespace naoloop::localization_bench
