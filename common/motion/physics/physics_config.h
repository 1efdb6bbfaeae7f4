// The settings of one physics run: robot cycle, physics step, floor, seed and the model's files.
#pragma once

#include <cstdint>
#include <string>

namespace naoloop::physics {

// Gravity of the simulated world (m/s^2), also the FSRs' newtons-to-kilograms factor.
inline constexpr double kGravityM_S2 = 9.81;

struct PhysicsConfig {
  double cycle_s = 0.012;        // robot cycle: LoLA 12 ms (83.3 Hz); 0.01 for the report's 100 Hz
  double timestep_s = 0.002;     // physics step; cycle_s must be a whole multiple
  double floor_pitch_deg = 0.0;  // floor inclined about world y: positive = uphill along +x
  double floor_roll_deg = 0.0;   // floor inclined about world x: positive = uphill along +y
  std::uint64_t seed = 1;        // sensor noise; same seed + same commands => identical run
  std::string urdf_path;         // empty: config/robots/nao.urdf (util::config_path)
  std::string masses_path;       // empty: config/robots/nao_masses.yaml
  std::string servo_path;        // empty: config/robots/nao_servo.yaml
  std::string sensors_path;      // empty: config/robots/nao_sensors.yaml
  bool sensor_noise = true;
};

// The files a config names, with the defaults of config/ filled in.
std::string urdf_path_of(const PhysicsConfig& config);
std::string masses_path_of(const PhysicsConfig& config);
std::string servo_path_of(const PhysicsConfig& config);
std::string sensors_path_of(const PhysicsConfig& config);

// Throws util::InputError naming the field when cycle_s / timestep_s / floor angles are unusable.
void validate(const PhysicsConfig& config);

// Physics steps per robot cycle (cycle_s / timestep_s, a whole number after validate()).
int steps_per_cycle(const PhysicsConfig& config);

}  // namespace naoloop::physics
