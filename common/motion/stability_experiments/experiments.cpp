#include "motion/stability_experiments/experiments.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace naoloop::stability_experiments {

const char* impulse_direction_name(ImpulseDirection direction) {
  switch (direction) {
    case ImpulseDirection::kBack:
      return "back";
    case ImpulseDirection::kSideKick:
      return "side_kick";
    case ImpulseDirection::kFront:
      break;
  }
  return "front";
}

namespace {

// The run lengths (s) that set quick() and tuning() apart, in this order.
struct RunLengths {
  double stand_s, settle_before_s, after_s, kick_after_s, walk_before_s, incline_seconds, speed_seconds;
};

// One seed, one impulse, one slope, two halvings and speeds from 0.2 m/s: the coarse searches of the
// quick and the tuning plans, with their run lengths.
ExperimentPlan coarse_plan(const RunLengths& lengths, double speed_step_mps) {
  ExperimentPlan p;
  p.seeds = {1};
  p.impulse_ns = {1.5};
  p.bisect_iterations = 2;
  p.slopes_deg = {4};
  p.speed_start_mps = 0.2;
  p.speed_step_mps = speed_step_mps;
  p.stand_s = lengths.stand_s;
  p.settle_before_s = lengths.settle_before_s;
  p.after_s = lengths.after_s;
  p.kick_after_s = lengths.kick_after_s;
  p.walk_before_s = lengths.walk_before_s;
  p.incline_seconds = lengths.incline_seconds;
  p.speed_seconds = lengths.speed_seconds;
  return p;
}

// Stand for plan.stand_s, then `request` for `seconds`; judged from `window_start_s` on.
Scenario after_stand(const ExperimentPlan& plan, std::string name, const walk::WalkRequest& request,
                     double seconds, double window_start_s) {
  Scenario s;
  s.name = std::move(name);
  s.parts = {{stand_request(), plan.stand_s}, {request, seconds}};
  s.window_start_s = window_start_s;
  s.settle_band_rad = plan.settle_band_rad;
  return s;
}

// A push of `impulse_ns` along the unit vector `direction`, spread over `duration_s` from `at_s` on.
Push impulse_push(double at_s, const Eigen::Vector3d& direction, double impulse_ns, double duration_s) {
  return {at_s, direction * (impulse_ns / duration_s), duration_s};
}

}  // namespace

// Run lengths: stand, settle before, after, kick after, walk before, incline, speed (s).
ExperimentPlan ExperimentPlan::quick() {
  ExperimentPlan p = coarse_plan({1.1, 0.6, 1.5, 0.5, 1.2, 2.0, 2.5}, 0.15);
  p.bisect_max_ns = 4.0;
  return p;
}

ExperimentPlan ExperimentPlan::tuning() { return coarse_plan({1.2, 0.8, 2.0, 0.8, 1.5, 3.0, 3.0}, 0.1); }

Scenario walk_in_place_impulse(const ExperimentPlan& plan, ImpulseDirection direction, double impulse_ns) {
  const double at_s = plan.stand_s + plan.settle_before_s;
  const double sign = direction == ImpulseDirection::kFront ? -1.0 : 1.0;
  Scenario s = after_stand(plan, std::string("walk_in_place_") + impulse_direction_name(direction),
                           walk_request(0.0), plan.settle_before_s + plan.after_s, at_s);
  s.pushes = {impulse_push(at_s, Eigen::Vector3d(sign, 0, 0), impulse_ns, plan.push_duration_s)};
  return s;
}

Scenario kick_side_impulse(const ExperimentPlan& plan, double impulse_ns) {
  const double at_s = plan.stand_s + plan.kick_push_at_s;
  Scenario s = after_stand(plan, "kick_side", kick_request(walk::WalkRequest::KickFoot::kLeft),
                           plan.kick_total_s + plan.kick_after_s, at_s);
  s.pushes = {impulse_push(at_s, Eigen::Vector3d(0, 1, 0), impulse_ns, plan.push_duration_s)};
  s.axis = Axis::kRoll;
  return s;
}

Scenario obstacle_collision(const ExperimentPlan& plan) {
  const double at_s = plan.stand_s + plan.walk_before_s;
  Scenario s = after_stand(plan, "obstacle", walk_request(plan.collision_speed_mps),
                           plan.walk_before_s + plan.after_s, at_s);
  s.pushes = {
      impulse_push(at_s, Eigen::Vector3d(-1, 0, 0), plan.collision_impulse_ns, plan.collision_duration_s)};
  return s;
}

Scenario incline_walk(const ExperimentPlan& plan, double slope_deg) {
  Scenario s = after_stand(plan, slope_deg >= 0 ? "incline_up" : "incline_down",
                           walk_request(plan.incline_speed_mps), plan.incline_seconds, plan.stand_s);
  s.floor_pitch_deg = slope_deg;
  return s;
}

Scenario forward_walk(const ExperimentPlan& plan, double speed_mps) {
  Scenario s = after_stand(plan, "forward_walk", walk_request(speed_mps), plan.speed_seconds, plan.stand_s);
  s.max_heading_change_rad = 0.5;
  return s;
}

Scenario impulse_scenario(const ExperimentPlan& plan, ImpulseDirection direction, double impulse_ns) {
  return direction == ImpulseDirection::kSideKick ? kick_side_impulse(plan, impulse_ns)
                                                  : walk_in_place_impulse(plan, direction, impulse_ns);
}

void parallel_for(std::size_t count, const std::function<void(std::size_t)>& task, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, count));
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < count; i = next++) {
        try {
          task(i);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
    });
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

namespace {

bool survives_every_seed(const ExperimentPlan& plan, const Scenario& scenario,
                         const ControllerFactory& controller, RunSettings settings) {
  for (std::uint64_t seed : plan.seeds) {
    settings.seed = seed;
    if (run_scenario(scenario, controller, settings).fell) return false;
  }
  return true;
}

}  // namespace

double max_survived_impulse(const ExperimentPlan& plan, ImpulseDirection direction,
                            const ControllerFactory& controller, const RunSettings& settings) {
  double lo = 0.0, hi = plan.bisect_max_ns;
  if (survives_every_seed(plan, impulse_scenario(plan, direction, hi), controller, settings)) return hi;
  for (int i = 0; i < plan.bisect_iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    (survives_every_seed(plan, impulse_scenario(plan, direction, mid), controller, settings) ? lo : hi) = mid;
  }
  return lo;
}

double max_forward_speed(const ExperimentPlan& plan, const ControllerFactory& controller,
                         const RunSettings& settings) {
  RunSettings s = settings;
  walk_engines::lift_forward_limit(s.engine, plan.speed_max_mps, s.engines);
  double best = 0.0;
  for (double v = plan.speed_start_mps; v <= plan.speed_max_mps + 1e-9; v += plan.speed_step_mps) {
    if (!survives_every_seed(plan, forward_walk(plan, v), controller, s)) break;
    best = v;
  }
  return best;
}

double incline_survived_deg(const ExperimentPlan& plan, const ControllerFactory& controller,
                            const RunSettings& settings) {
  double best = 0.0;
  for (double slope : plan.slopes_deg) {
    if (!survives_every_seed(plan, incline_walk(plan, slope), controller, settings) ||
        !survives_every_seed(plan, incline_walk(plan, -slope), controller, settings)) {
      break;
    }
    best = slope;
  }
  return best;
}

}  // namespace naoloop::stability_experiments
