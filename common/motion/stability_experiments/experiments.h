// The four experiments of the MRL-SPL report (section 1.2) and its speed claim, as scripted scenarios
// on the physics-simulated NAO (scenario_run.h), and the searches over them.
//
// Every run: stand (stand-up included) for stand_s, then the experiment; 10 ms cycles; seeded sensor
// noise. Choices (the report describes its rig only in words):
//   walk-in-place impulse   walking in place for settle_before_s, then a push on the torso for
//                           push_duration_s (a pendulum's hit, as the report's): from the front = force
//                           towards -x, from the back = towards +x; then after_s more of walking.
//                           Judged on the torso pitch (AngleY).
//   kick impulse            a kick with the left foot (standing on the right) from the stand; a push from
//                           the right side (force towards +y) kick_push_at_s after the kick starts (the
//                           kicking foot in the air), for push_duration_s. Judged on the torso roll (AngleX).
//   obstacle collision      walking forward at collision_speed_mps; after walk_before_s the torso hits an
//                           obstacle: a horizontal push towards -x of collision_impulse_ns over
//                           collision_duration_s (a short stop of the torso instead of a box in the model:
//                           the same hit in every run, independent of where the feet are). Pitch.
//   incline                 walking at incline_speed_mps for incline_seconds on a floor pitched by the
//                           slope (up: +deg, down: -deg, PhysicsConfig floor_pitch_deg). Pitch.
//   speed                   walking forward for speed_seconds at speeds from speed_start_mps in steps of
//                           speed_step_mps (max_forward_mps lifted to speed_max_mps so nothing clamps);
//                           a run that falls or turns by more than 0.5 rad (up on slipping feet, not
//                           walking) fails. The fastest speed before the first failure.
// A survived run: the judge's ground truth never says fallen.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "motion/stability_experiments/scenario_run.h"

namespace naoloop::stability_experiments {

enum class ImpulseDirection { kFront, kBack, kSideKick };
const char* impulse_direction_name(ImpulseDirection direction);  // "front", "back", "side_kick"

struct ExperimentPlan {
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  double stand_s = 1.5;
  // Walk-in-place impulses
  std::vector<double> impulse_ns = {1.0, 2.0, 3.0};  // the fixed magnitudes, each from front and back
  double settle_before_s = 1.0;
  double after_s = 2.5;
  double push_duration_s = 0.1;
  double settle_band_rad = 0.05;
  // Kick impulse
  double kick_total_s = walk::KickParameters{}.total_s();  // the kick's length (walk.yaml ships the defaults)
  double kick_push_at_s = 1.1;
  double kick_after_s = 1.5;
  double kick_impulse_ns = 1.0;  // the magnitude of the fixed kick runs (and the figure)
  // Bisection of the largest survived impulse: [0, bisect_max_ns], bisect_iterations halvings
  double bisect_max_ns = 8.0;
  int bisect_iterations = 6;
  // Obstacle collision
  double collision_speed_mps = 0.25;
  double walk_before_s = 2.5;
  double collision_impulse_ns = 1.0;
  double collision_duration_s = 0.05;
  // Incline
  std::vector<double> slopes_deg = {2, 4, 6, 8, 10};
  double incline_speed_mps = 0.15;
  double incline_seconds = 8.0;
  // Speed
  double speed_seconds = 30.0;
  double speed_start_mps = 0.1, speed_step_mps = 0.025, speed_max_mps = 0.6;

  static ExperimentPlan full() { return {}; }
  static ExperimentPlan quick();   // one seed, short runs, coarse searches: seconds on two cores (CI)
  static ExperimentPlan tuning();  // the runs the tuner's objective is made of (tuning.h)
};

Scenario walk_in_place_impulse(const ExperimentPlan& plan, ImpulseDirection direction, double impulse_ns);
Scenario kick_side_impulse(const ExperimentPlan& plan, double impulse_ns);
Scenario obstacle_collision(const ExperimentPlan& plan);
Scenario incline_walk(const ExperimentPlan& plan, double slope_deg);  // signed: + up, - down
Scenario forward_walk(const ExperimentPlan& plan, double speed_mps);
// The scenario of an impulse experiment by direction (walk in place or the kick).
Scenario impulse_scenario(const ExperimentPlan& plan, ImpulseDirection direction, double impulse_ns);

// Runs tasks 0..count-1 on up to `threads` threads (0: the hardware's); each task is independent (its own
// robot), so the results do not depend on the thread count.
void parallel_for(std::size_t count, const std::function<void(std::size_t)>& task, unsigned threads = 0);

// The largest impulse (N s) survived on every seed of the plan, by bisection on [0, bisect_max_ns].
double max_survived_impulse(const ExperimentPlan& plan, ImpulseDirection direction,
                            const ControllerFactory& controller, const RunSettings& settings);
// The fastest forward speed walked for speed_seconds on every seed.
double max_forward_speed(const ExperimentPlan& plan, const ControllerFactory& controller,
                         const RunSettings& settings);
// The largest slope of the plan walked both up and down on every seed, with every smaller slope walked
// too (0 if the smallest fails).
double incline_survived_deg(const ExperimentPlan& plan, const ControllerFactory& controller,
                            const RunSettings& settings);

}  // namespace naoloop::stability_experiments
