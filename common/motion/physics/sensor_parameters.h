// Noise and filter settings of the simulated NAO's sensors, from config/robots/nao_sensors.yaml
// (the file's header explains each figure).
#pragma once

#include <string>

namespace naoloop::physics {

struct SensorParameters {
  std::string source;
  double encoder_noise_rad = 0.0;
  int encoder_bits = 12;
  double gyro_noise_rad_s = 0.0;
  double accel_noise_m_s2 = 0.0;
  double angle_filter_time_constant_s = 0.5;
  double fsr_noise_kg = 0.0;
};

// Throws util::InputError naming the file and the field for any problem.
SensorParameters load_sensor_parameters(const std::string& path);

}  // namespace naoloop::physics
