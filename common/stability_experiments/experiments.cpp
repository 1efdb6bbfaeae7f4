#include "stability_experiments/experiments.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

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

ExperimentPlan ExperimentPlan::quick() {
  ExperimentPlan p;
  p.seeds = {1};
  p.stand_s = 1.1;
  p.impulse_ns = {1.5};
  p.settle_before_s = 0.6;
  p.after_s = 1.5;
  p.kick_after_s = 0.5;
  p.bisect_max_ns = 4.0;
  p.bisect_iterations = 2;
  p.walk_before_s = 1.2;
  p.slopes_deg = {4};
  p.incline_seconds = 2.0;
  p.speed_seconds = 2.5;
  p.speed_start_mps = 0.2;
  p.speed_step_mps = 0.15;
  return p;
}

ExperimentPlan ExperimentPlan::tuning() {
  ExperimentPlan p;
  p.seeds = {1};
  p.stand_s = 1.2;
  p.impulse_ns = {1.5};
  p.settle_before_s = 0.8;
  p.after_s = 2.0;
  p.kick_after_s = 0.8;
  p.bisect_iterations = 2;
  p.walk_before_s = 1.5;
  p.slopes_deg = {4};
  p.incline_seconds = 3.0;
  p.speed_seconds = 3.0;
  p.speed_start_mps = 0.2;
  p.speed_step_mps = 0.1;
  return p;
}

Scenario walk_in_place_impulse(const ExperimentPlan& plan, ImpulseDirection direction, double impulse_ns) {
  Scenario s;
  s.name = std::string("walk_in_place_") + impulse_direction_name(direction);
  s.parts = {{stand_request(), plan.stand_s}, {walk_request(0.0), plan.settle_before_s + plan.after_s}};
  const double at_s = plan.stand_s + plan.settle_before_s;
  const double sign = direction == ImpulseDirection::kFront ? -1.0 : 1.0;
  s.pushes = {{at_s, Eigen::Vector3d(sign * impulse_ns / plan.push_duration_s, 0, 0), plan.push_duration_s}};
  s.window_start_s = at_s;
  s.settle_band_rad = plan.settle_band_rad;
  return s;
}

Scenario kick_side_impulse(const ExperimentPlan& plan, double impulse_ns) {
  Scenario s;
  s.name = "kick_side";
  const double kick_s = plan.kick_total_s;
  s.parts = {{stand_request(), plan.stand_s},
             {kick_request(walk::WalkRequest::KickFoot::kLeft), kick_s + plan.kick_after_s}};
  const double at_s = plan.stand_s + plan.kick_push_at_s;
  s.pushes = {{at_s, Eigen::Vector3d(0, impulse_ns / plan.push_duration_s, 0), plan.push_duration_s}};
  s.axis = Axis::kRoll;
  s.window_start_s = at_s;
  s.settle_band_rad = plan.settle_band_rad;
  return s;
}

Scenario obstacle_collision(const ExperimentPlan& plan) {
  Scenario s;
  s.name = "obstacle";
  s.parts = {{stand_request(), plan.stand_s},
             {walk_request(plan.collision_speed_mps), plan.walk_before_s + plan.after_s}};
  const double at_s = plan.stand_s + plan.walk_before_s;
  s.pushes = {{at_s, Eigen::Vector3d(-plan.collision_impulse_ns / plan.collision_duration_s, 0, 0),
               plan.collision_duration_s}};
  s.window_start_s = at_s;
  s.settle_band_rad = plan.settle_band_rad;
  return s;
}

Scenario incline_walk(const ExperimentPlan& plan, double slope_deg) {
  Scenario s;
  s.name = slope_deg >= 0 ? "incline_up" : "incline_down";
  s.parts = {{stand_request(), plan.stand_s}, {walk_request(plan.incline_speed_mps), plan.incline_seconds}};
  s.floor_pitch_deg = slope_deg;
  s.window_start_s = plan.stand_s;
  s.settle_band_rad = plan.settle_band_rad;
  return s;
}

Scenario forward_walk(const ExperimentPlan& plan, double speed_mps) {
  Scenario s;
  s.name = "forward_walk";
  s.parts = {{stand_request(), plan.stand_s}, {walk_request(speed_mps), plan.speed_seconds}};
  s.window_start_s = plan.stand_s;
  s.settle_band_rad = plan.settle_band_rad;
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
  s.walk.max_forward_mps = std::max(s.walk.max_forward_mps, plan.speed_max_mps);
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
