// stability_probe CONTROLLER EXPERIMENT VALUE [--balance FILE] [--seed N] [--trace]: one experiment run
// (common/motion/stability_experiments) and its metrics, for exploring gains by hand. EXPERIMENT: front,
// back, side_kick (VALUE = impulse, N s), obstacle (VALUE = impulse), incline (VALUE = signed slope, deg),
// speed (VALUE = m/s, 30 s or --seconds), side (VALUE = m/s left), turn (VALUE = rad/s); --engine NAME.
// --trace prints the measured angle every 10 cycles.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "motion/stability_experiments/experiments.h"

using namespace naoloop::stability_experiments;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(
        stderr, "usage: stability_probe CONTROLLER EXPERIMENT VALUE [--balance FILE] [--seed N] [--trace]\n");
    return 2;
  }
  const std::string controller = argv[1], experiment = argv[2];
  const double value = std::atof(argv[3]);
  std::string balance;
  RunSettings settings;
  ExperimentPlan plan;
  bool print_trace = false, print_cycles = false;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--balance" && i + 1 < argc)
      balance = argv[++i];
    else if (a == "--seed" && i + 1 < argc)
      settings.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--engine" && i + 1 < argc)
      settings.engine = argv[++i];
    else if (a == "--seconds" && i + 1 < argc)
      plan.speed_seconds = std::atof(argv[++i]);
    else if (a == "--cycles")
      print_cycles = true;
    else if (a == "--trace")
      print_trace = true;
  }
  Scenario s;
  if (experiment == "front")
    s = walk_in_place_impulse(plan, ImpulseDirection::kFront, value);
  else if (experiment == "back")
    s = walk_in_place_impulse(plan, ImpulseDirection::kBack, value);
  else if (experiment == "side_kick")
    s = kick_side_impulse(plan, value);
  else if (experiment == "obstacle") {
    plan.collision_impulse_ns = value;
    s = obstacle_collision(plan);
  } else if (experiment == "incline")
    s = incline_walk(plan, value);
  else if (experiment == "speed") {
    naoloop::walk_engines::lift_forward_limit(settings.engine, 0.6, settings.engines);
    s = forward_walk(plan, value);
  } else if (experiment == "side" || experiment == "turn") {
    naoloop::walk_engines::lift_forward_limit(settings.engine, 0.6, settings.engines);
    s = forward_walk(plan, 0.0);
    (experiment == "side" ? s.parts[1].request.left_mps : s.parts[1].request.turn_rad_s) = value;
    s.max_heading_change_rad = 1e9;
  } else {
    std::fprintf(stderr, "unknown experiment %s\n", experiment.c_str());
    return 2;
  }
  Trace trace;
  long cycle = 0;
  double gyro_yaw = 0;
  const CycleObserver observer = [&](double t, const naoloop::walk::WalkSensors& in,
                                     const naoloop::walk::WalkOutput& out,
                                     const naoloop::physics::GroundTruth& truth) {
    gyro_yaw +=
        (in.gyro_rad_s[1] * std::sin(in.torso_roll_rad) + in.gyro_rad_s[2] * std::cos(in.torso_roll_rad)) /
        std::cos(in.torso_pitch_rad) * in.dt_s;
    if (!print_cycles || cycle++ % 5 != 0) return;
    const auto& z = out.zmp;
    const double true_yaw =
        std::atan2(truth.torso_in_world.rotation()(1, 0), truth.torso_in_world.rotation()(0, 0));
    std::printf(
        "%6.2f %-5s %-5s ph %.2f com %6.3f %6.3f ref %6.3f %6.3f meas %6.3f %6.3f | true %6.3f %6.3f "
        "yaw %6.3f gyro %6.3f odo %6.3f pitch %6.3f roll %6.3f turn %6.3f\n",
        t, naoloop::stability::motion_mode_name(out.mode), naoloop::stability::support_foot_name(out.support),
        out.phase, z.com_m[0], z.com_m[1], z.reference_m[0], z.reference_m[1], z.measured_m[0],
        z.measured_m[1], truth.com_in_world.x(), truth.com_in_world.y(), true_yaw, gyro_yaw,
        out.odometry.theta_rad, in.torso_pitch_rad, in.torso_roll_rad, out.turn_rad_s);
  };
  const RunMetrics m = run_scenario(s, named_controller(controller, balance), settings, &trace, observer);
  if (print_trace) {
    for (std::size_t k = 0; k < trace.time_s.size(); k += 10) {
      std::printf("%6zu %7.3f %8.4f\n", k, trace.time_s[k], trace.angle_rad[k]);
    }
  }
  std::printf(
      "%s %s %.3f: %s at %.2f s, peak %.3f rad, settle %.2f s, rms %.3f rad, distance %.2f m, heading %.2f\n",
      controller.c_str(), experiment.c_str(), value, m.fell ? "FELL" : "up", m.fell_at_s, m.peak_torso_rad,
      m.settle_s, m.rms_torso_rad, m.distance_m, m.heading_change_rad);
  return 0;
}
