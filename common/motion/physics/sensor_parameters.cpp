#include "motion/physics/sensor_parameters.h"

#include "platform/config/yaml_fields.h"

namespace naoloop::physics {

SensorParameters load_sensor_parameters(const std::string& path) {
  using config::Range;
  const config::YamlFile file = config::YamlFile::load(path);
  const config::Fields root = file.root();
  root.allow_only({"encoder", "gyro", "accelerometer", "angle_filter", "fsr"});
  SensorParameters parameters;
  parameters.source = path;

  const config::Fields encoder = root.map("encoder");
  encoder.allow_only({"noise_rad", "bits"});
  parameters.encoder_noise_rad = encoder.number("noise_rad", Range::closed(0.0, 0.1));
  parameters.encoder_bits = encoder.integer("bits", 8, 24);

  const config::Fields gyro = root.map("gyro");
  gyro.allow_only({"noise_rad_s"});
  parameters.gyro_noise_rad_s = gyro.number("noise_rad_s", Range::closed(0.0, 1.0));

  const config::Fields accelerometer = root.map("accelerometer");
  accelerometer.allow_only({"noise_m_s2"});
  parameters.accel_noise_m_s2 = accelerometer.number("noise_m_s2", Range::closed(0.0, 5.0));

  const config::Fields filter = root.map("angle_filter");
  filter.allow_only({"time_constant_s"});
  parameters.angle_filter_time_constant_s = filter.number("time_constant_s", Range::positive(100.0));

  const config::Fields fsr = root.map("fsr");
  fsr.allow_only({"noise_kg"});
  parameters.fsr_noise_kg = fsr.number("noise_kg", Range::closed(0.0, 1.0));
  return parameters;
}

}  // namespace naoloop::physics
