// The sensor frame. Two conventions differ between public LoLA clients; the choices here:
//
// Accelerometer sign: LoLA reports the negated specific force (an upright robot at rest reads about
//   -9.81 m/s^2 on z). B-Human's NaoProvider.cpp (update(InertialSensorData): "Invert accelerometer
//   signs", acc *= -1) and the HULKs negate all three axes; so does this codec, giving the
//   project's convention (frames.h: +9.81 on z at rest). The gyroscope and Angles are used as sent
//   by all of them.
// Battery order: [charge, status, current, temperature]. HULKs tools/hula/src/lola.rs (struct
//   Battery: charge, status, current, temperature) and B-Human's NaoProvider.cpp agree, and the
//   HTWK/NomadZ LoLA frame handler notes that "the order for battery values in Softbank's
//   documentation is wrong"; the documented order is the one other clients follow.
#include "msgpack_fields.h"
#include "robot_io/lola/codec.h"

namespace naoloop::lola {
namespace {

JointValues joints(const msgpack::object& map, const char* key) {
  return lola_to_wire(detail::numbers<kNumJoints>(map, key));
}

}  // namespace

SensorFrame decode_sensor_frame(const std::uint8_t* data, std::size_t size) {
  const auto handle = detail::unpack_map(data, size);
  const msgpack::object& map = handle.get();
  SensorFrame f;
  const auto config = detail::strings<4>(map, "RobotConfig");
  f.robot_config = {config[0], config[1], config[2], config[3]};
  const auto accel = detail::numbers<3>(map, "Accelerometer");
  for (std::size_t i = 0; i < 3; ++i) f.accel_m_s2[i] = -accel[i];
  f.angles_rad = detail::numbers<2>(map, "Angles");
  const auto battery = detail::numbers<4>(map, "Battery");
  f.battery = {battery[0], battery[1], battery[2], battery[3]};
  f.current_a = joints(map, "Current");
  f.fsr_kg = detail::numbers<8>(map, "FSR");
  f.gyro_rad_s = detail::numbers<3>(map, "Gyroscope");
  f.position_rad = joints(map, "Position");
  f.sonar_m = detail::numbers<2>(map, "Sonar");
  f.stiffness = joints(map, "Stiffness");
  f.temperature_c = joints(map, "Temperature");
  f.touch = detail::numbers<14>(map, "Touch");
  f.status = joints(map, "Status");
  return f;
}

Bytes encode_sensor_frame(const SensorFrame& f) {
  detail::MapWriter w(13);
  w.strings<4>("RobotConfig", {f.robot_config.body_id, f.robot_config.body_version, f.robot_config.head_id,
                               f.robot_config.head_version});
  w.numbers<3>("Accelerometer", {-f.accel_m_s2[0], -f.accel_m_s2[1], -f.accel_m_s2[2]});
  w.numbers("Angles", f.angles_rad);
  w.numbers<4>("Battery",
               {f.battery.charge_fraction, f.battery.status, f.battery.current_a, f.battery.temperature_c});
  w.numbers("Current", wire_to_lola(f.current_a));
  w.numbers("FSR", f.fsr_kg);
  w.numbers("Gyroscope", f.gyro_rad_s);
  w.numbers("Position", wire_to_lola(f.position_rad));
  w.numbers("Sonar", f.sonar_m);
  w.numbers("Stiffness", wire_to_lola(f.stiffness));
  w.numbers("Temperature", wire_to_lola(f.temperature_c));
  w.numbers("Touch", f.touch);
  w.numbers("Status", wire_to_lola(f.status));
  return w.bytes();
}

}  // namespace naoloop::lola
