#include "motion/physics/physics_config.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"

namespace naoloop::physics {
namespace {

std::string or_default(const std::string& path, const char* relative) {
  return path.empty() ? util::config_path(relative) : path;
}

}  // namespace

std::string urdf_path_of(const PhysicsConfig& config) {
  return or_default(config.urdf_path, "robots/nao.urdf");
}
std::string masses_path_of(const PhysicsConfig& config) {
  return or_default(config.masses_path, "robots/nao_masses.yaml");
}
std::string servo_path_of(const PhysicsConfig& config) {
  return or_default(config.servo_path, "robots/nao_servo.yaml");
}
std::string sensors_path_of(const PhysicsConfig& config) {
  return or_default(config.sensors_path, "robots/nao_sensors.yaml");
}

void validate(const PhysicsConfig& config) {
  const std::string source = "PhysicsConfig";
  if (!(config.timestep_s > 0.0 && config.timestep_s <= 0.01)) {
    throw util::InputError(source, "timestep_s",
                           "must be in (0, 0.01] s, got " + std::to_string(config.timestep_s));
  }
  if (!(config.cycle_s >= config.timestep_s && config.cycle_s <= 0.1)) {
    throw util::InputError(source, "cycle_s",
                           "must be in [timestep_s, 0.1] s, got " + std::to_string(config.cycle_s));
  }
  const double ratio = config.cycle_s / config.timestep_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6) {
    throw util::InputError(source, "cycle_s",
                           "must be a whole multiple of timestep_s (" + std::to_string(config.timestep_s) +
                               " s), got " + std::to_string(config.cycle_s));
  }
  // steps_per_cycle() is an int: more steps than it holds would wrap (2^33 read as 0).
  constexpr int kMaxStepsPerCycle = std::numeric_limits<int>::max();
  if (ratio > kMaxStepsPerCycle) {
    std::ostringstream steps;
    steps.precision(10);
    steps << ratio;
    throw util::InputError(source, "timestep_s",
                           "makes " + steps.str() + " steps per cycle, more than " +
                               std::to_string(kMaxStepsPerCycle) + " (got " +
                               std::to_string(config.timestep_s) + " s)");
  }
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"floor_pitch_deg", config.floor_pitch_deg},
        std::pair<const char*, double>{"floor_roll_deg", config.floor_roll_deg}}) {
    if (!(std::abs(value) <= 30.0)) {
      throw util::InputError(source, name, "must be within +-30 deg, got " + std::to_string(value));
    }
  }
}

int steps_per_cycle(const PhysicsConfig& config) {
  return static_cast<int>(std::lround(config.cycle_s / config.timestep_s));
}

}  // namespace naoloop::physics
