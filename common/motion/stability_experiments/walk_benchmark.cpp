#include "motion/stability_experiments/walk_benchmark.h"

#include <time.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

#include "motion/stability_experiments/experiments.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::stability_experiments {
namespace {

enum class Motion { kForward, kBackward, kSideways, kTurn };

const char* motion_name(Motion m) {
  switch (m) {
    case Motion::kBackward:
      return "backward";
    case Motion::kSideways:
      return "sideways";
    case Motion::kTurn:
      return "turn";
    case Motion::kForward:
      break;
  }
  return "forward";
}

walk::WalkRequest request_of(Motion m, double v) {
  walk::WalkRequest r = walk_request(0.0);
  if (m == Motion::kForward) r.forward_mps = v;
  if (m == Motion::kBackward) r.forward_mps = -v;
  if (m == Motion::kSideways) r.left_mps = v;
  if (m == Motion::kTurn) r.turn_rad_s = v;
  return r;
}

double heading_of(const physics::GroundTruth& t) {
  const Eigen::Vector3d x = t.torso_in_world.rotation().col(0);
  return std::atan2(x.y(), x.x());
}

struct Hold {
  bool fell = false;
  double over_ground = 0;  // m/s or rad/s along the motion
  double heading_change_rad = 0;
  long single_cycles = 0, inside_cycles = 0, zmp_cycles = 0;
  double zmp_error_sq = 0;
  WalkTrace trace;
};

// The support sole's polygon (ground frame pose x, y, yaw) contains p.
bool inside(const std::array<double, 3>& sole, bool left, const preview_walk::FootOutline& o, double px,
            double py) {
  const double c = std::cos(sole[2]), s = std::sin(sole[2]);
  const double dx = px - sole[0], dy = py - sole[1];
  const double x = c * dx + s * dy, y = -s * dx + c * dy;
  const double outer = left ? o.outer_m : o.inner_m, inner = left ? o.inner_m : o.outer_m;
  return x <= o.front_m && x >= -o.back_m && y <= outer && y >= -inner;
}

void record(const walk::WalkOutput& out, const physics::GroundTruth& truth, double t, WalkTrace& w) {
  const walk::ZmpState& z = out.zmp;
  w.time_s.push_back(t);
  w.com_x_m.push_back(z.com_m[0]);
  w.com_y_m.push_back(z.com_m[1]);
  w.zmp_ref_x_m.push_back(z.reference_m[0]);
  w.zmp_ref_y_m.push_back(z.reference_m[1]);
  w.zmp_x_m.push_back(z.measured_valid ? z.measured_m[0] : std::nan(""));
  w.zmp_y_m.push_back(z.measured_valid ? z.measured_m[1] : std::nan(""));
  w.left_x_m.push_back(z.left_foot[0]);
  w.left_y_m.push_back(z.left_foot[1]);
  w.right_x_m.push_back(z.right_foot[0]);
  w.right_y_m.push_back(z.right_foot[1]);
  w.true_x_m.push_back(truth.torso_in_world.translation().x());
  w.true_y_m.push_back(truth.torso_in_world.translation().y());
}

Hold hold(const WalkBenchPlan& plan, Motion m, double v, const ControllerFactory& controller,
          const RunSettings& settings, bool keep_trace) {
  Scenario s;
  s.name = motion_name(m);
  s.parts = {{stand_request(), plan.stand_s}, {request_of(m, v), plan.hold_s}};
  s.window_start_s = plan.stand_s;
  Hold h;
  bool started = false;
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), last = Eigen::Vector2d::Zero();
  double start_heading = 0, last_heading = 0;
  const preview_walk::FootOutline& foot = settings.engines.preview.foot;
  const CycleObserver observer = [&](double t, const walk::WalkSensors&, const walk::WalkOutput& out,
                                     const physics::GroundTruth& truth) {
    const double heading = heading_of(truth);
    last = truth.torso_in_world.translation().head<2>();
    if (!started && t >= plan.stand_s) {
      started = true;
      start = last;
      start_heading = last_heading = heading;
    }
    if (!started) return;
    h.heading_change_rad += std::remainder(heading - last_heading, 2 * M_PI);
    last_heading = heading;
    if (keep_trace && out.zmp.valid) record(out, truth, t, h.trace);
    const walk::ZmpState& z = out.zmp;
    if (!z.valid || out.mode != stability::MotionMode::kWalk || !z.measured_valid) return;
    const double ex = z.measured_m[0] - z.reference_m[0], ey = z.measured_m[1] - z.reference_m[1];
    h.zmp_error_sq += ex * ex + ey * ey;
    ++h.zmp_cycles;
    if (out.support == stability::SupportFoot::kBoth) return;
    ++h.single_cycles;
    const bool left = out.support == stability::SupportFoot::kLeft;
    if (inside(left ? z.left_foot : z.right_foot, left, foot, z.measured_m[0], z.measured_m[1]))
      ++h.inside_cycles;
  };
  const RunMetrics metrics = run_scenario(s, controller, settings, nullptr, observer);
  h.fell = metrics.fell;
  const Eigen::Vector2d d = Eigen::Rotation2Dd(-start_heading) * (last - start);
  const double along = m == Motion::kForward    ? d.x()
                       : m == Motion::kBackward ? -d.x()
                       : m == Motion::kSideways ? d.y()
                                                : h.heading_change_rad;
  h.over_ground = along / plan.hold_s;
  return h;
}

struct LadderResult {
  double commanded = 0, over_ground = 0, heading_drift_rad = 0;
  Hold first_seed;  // of the fastest held speed
};

}  // namespace

WalkBenchPlan WalkBenchPlan::quick() {
  WalkBenchPlan p;
  p.seeds = {1};
  p.hold_s = 30.0;
  p.forward = {0.15, 0.1, 0.45};
  p.backward = {0.1, 0.1, 0.3};
  p.sideways = {0.05, 0.1, 0.25};
  p.turn = {0.5, 0.5, 2.5};
  p.bisect_iterations = 2;
  p.impulse_after_s = 2.0;
  p.timing_cycles = 1000;
  return p;
}

namespace {

struct Counter {
  std::mutex mutex;
  int falls = 0, runs = 0;
  void add(bool fell) {
    const std::lock_guard<std::mutex> lock(mutex);
    ++runs;
    if (fell) ++falls;
  }
};

// The fastest speed of the ladder held on every seed (the ladder stops at the first that falls).
LadderResult climb(const WalkBenchPlan& plan, Motion m, const SpeedLadder& ladder, const ControllerFactory& c,
                   const RunSettings& settings, Counter& counter) {
  LadderResult best;
  for (double v = ladder.start; v <= ladder.max + 1e-9; v += ladder.step) {
    std::vector<Hold> runs(plan.seeds.size());
    parallel_for(plan.seeds.size(), [&](std::size_t i) {
      RunSettings s = settings;
      s.seed = plan.seeds[i];
      runs[i] = hold(plan, m, v, c, s, i == 0 && m == Motion::kForward);
      counter.add(runs[i].fell);
    });
    bool fell = false;
    double worst = std::numeric_limits<double>::infinity(), drift = 0;
    for (const Hold& h : runs) {
      fell = fell || h.fell;
      worst = std::min(worst, h.over_ground);
      drift = std::max(drift, std::abs(h.heading_change_rad));
    }
    if (fell) break;
    if (best.commanded > 0 && worst <= best.over_ground) continue;  // held, but no faster over the ground
    best.commanded = v;
    best.over_ground = worst;
    best.heading_drift_rad = drift;
    best.first_seed = std::move(runs.front());
  }
  return best;
}

double max_impulse(const WalkBenchPlan& plan, const Eigen::Vector3d& direction, const ControllerFactory& c,
                   const RunSettings& settings, Counter& counter) {
  const auto survives = [&](double impulse_ns) {
    Scenario s;
    s.name = "walk_push";
    s.parts = {{stand_request(), plan.stand_s},
               {walk_request(plan.impulse_speed_mps), plan.impulse_walk_s + plan.impulse_after_s}};
    s.pushes = {{plan.stand_s + plan.impulse_walk_s, direction * (impulse_ns / plan.push_s), plan.push_s}};
    std::vector<char> fell(plan.seeds.size(), 0);
    parallel_for(plan.seeds.size(), [&](std::size_t i) {
      RunSettings r = settings;
      r.seed = plan.seeds[i];
      fell[i] = run_scenario(s, c, r).fell ? 1 : 0;
      counter.add(fell[i] != 0);
    });
    return std::find(fell.begin(), fell.end(), 1) == fell.end();
  };
  double lo = 0.0, hi = plan.bisect_max_ns;
  if (survives(hi)) return hi;
  for (int i = 0; i < plan.bisect_iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    (survives(mid) ? lo : hi) = mid;
  }
  return lo;
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU time per engine step (balance controller included) on an ideal robot walking.
double cycle_time_us(const WalkBenchPlan& plan, const std::string& engine, const ControllerFactory& c,
                     const RunSettings& settings) {
  const std::shared_ptr<const kinematics::NaoModel> model = robot_model_of(settings);
  const auto walker = walk_engines::make_walking_engine(engine, *model, settings.engines);
  const auto balance = c();
  walk::WalkSensors in;
  in.dt_s = settings.cycle_s;
  in.joint_position_rad = walker->stand_pose_rad();
  const auto cycle = [&] { in.joint_position_rad = walker->step(in, balance.get()).position_rad; };
  for (long k = 0; k < std::lround(plan.stand_s / settings.cycle_s); ++k) cycle();
  walker->request(walk_request(plan.impulse_speed_mps));
  for (int k = 0; k < 100; ++k) cycle();
  const double start = thread_cpu_s();
  for (int k = 0; k < plan.timing_cycles; ++k) cycle();
  return 1e6 * (thread_cpu_s() - start) / std::max(1, plan.timing_cycles);
}

}  // namespace

EngineFigures run_walk_benchmark(const WalkBenchPlan& plan, const std::string& engine,
                                 const ControllerFactory& controller, const RunSettings& settings_in,
                                 const std::function<void(const std::string&)>& progress) {
  RunSettings settings = settings_in;
  settings.engine = engine;
  walk_engines::lift_forward_limit(engine, plan.forward.max, settings.engines);
  walk::WalkParameters& w = settings.engines.walk2014;
  w.max_backward_mps = std::max(w.max_backward_mps, plan.backward.max);
  w.max_left_mps =
      std::max(w.max_left_mps, std::min(0.2, plan.sideways.max));  // walk.yaml's range ends at 0.2
  w.max_turn_rad_s = std::max(w.max_turn_rad_s, std::min(2.0, plan.turn.max));  // and 2 rad/s
  preview_walk::PreviewWalkParameters& p = settings.engines.preview;
  p.max_backward_mps = std::max(p.max_backward_mps, plan.backward.max);
  p.max_left_mps = std::max(p.max_left_mps, plan.sideways.max);
  p.max_turn_rad_s = std::max(p.max_turn_rad_s, plan.turn.max);
  const auto say = [&](const std::string& line) {
    if (progress) progress(engine + ": " + line);
  };
  EngineFigures f;
  f.engine = engine;
  Counter counter;
  const LadderResult forward = climb(plan, Motion::kForward, plan.forward, controller, settings, counter);
  f.forward_mps = forward.over_ground;
  f.forward_commanded_mps = forward.commanded;
  f.heading_drift_rad = forward.heading_drift_rad;
  f.speed_ratio = forward.commanded > 0 ? forward.over_ground / forward.commanded : 0.0;
  const Hold& h = forward.first_seed;
  const bool planned = !h.trace.time_s.empty();
  f.zmp_in_support =
      planned && h.single_cycles > 0 ? static_cast<double>(h.inside_cycles) / h.single_cycles : std::nan("");
  f.zmp_rms_mm = planned && h.zmp_cycles > 0 ? 1e3 * std::sqrt(h.zmp_error_sq / h.zmp_cycles) : std::nan("");
  f.trace = h.trace;
  say("forward done");
  f.backward_mps = climb(plan, Motion::kBackward, plan.backward, controller, settings, counter).over_ground;
  f.sideways_mps = climb(plan, Motion::kSideways, plan.sideways, controller, settings, counter).over_ground;
  f.turn_rad_s = climb(plan, Motion::kTurn, plan.turn, controller, settings, counter).over_ground;
  say("speeds done");
  f.max_impulse_front_ns = max_impulse(plan, Eigen::Vector3d(-1, 0, 0), controller, settings, counter);
  f.max_impulse_back_ns = max_impulse(plan, Eigen::Vector3d(1, 0, 0), controller, settings, counter);
  f.max_impulse_side_ns = max_impulse(plan, Eigen::Vector3d(0, 1, 0), controller, settings, counter);
  say("impulses done");
  f.cycle_us = cycle_time_us(plan, engine, controller, settings);
  f.falls = counter.falls;
  f.runs = counter.runs;
  return f;
}

}  // namespace naoloop::stability_experiments
