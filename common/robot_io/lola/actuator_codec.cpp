// The actuator frame: what the robot is sent every cycle.
#include "msgpack_fields.h"
#include "robot_io/lola/codec.h"

namespace naoloop::lola {

ActuatorFrame decode_actuator_frame(const std::uint8_t* data, std::size_t size) {
  const auto handle = detail::unpack_map(data, size);
  const msgpack::object& map = handle.get();
  ActuatorFrame f;
  f.chest = detail::numbers<3>(map, "Chest");
  f.l_ear = detail::numbers<10>(map, "LEar");
  f.l_eye = detail::numbers<24>(map, "LEye");
  f.l_foot = detail::numbers<3>(map, "LFoot");
  f.position_rad = lola_to_wire(detail::numbers<kNumJoints>(map, "Position"));
  f.r_ear = detail::numbers<10>(map, "REar");
  f.r_eye = detail::numbers<24>(map, "REye");
  f.r_foot = detail::numbers<3>(map, "RFoot");
  f.skull = detail::numbers<12>(map, "Skull");
  f.sonar = detail::booleans<2>(map, "Sonar");
  f.stiffness = lola_to_wire(detail::numbers<kNumJoints>(map, "Stiffness"));
  return f;
}

Bytes encode_actuator_frame(const ActuatorFrame& f) {
  detail::MapWriter w(11);
  w.numbers("Chest", f.chest);
  w.numbers("LEar", f.l_ear);
  w.numbers("LEye", f.l_eye);
  w.numbers("LFoot", f.l_foot);
  w.numbers("Position", wire_to_lola(f.position_rad));
  w.numbers("REar", f.r_ear);
  w.numbers("REye", f.r_eye);
  w.numbers("RFoot", f.r_foot);
  w.numbers("Skull", f.skull);
  w.booleans("Sonar", f.sonar);
  w.numbers("Stiffness", wire_to_lola(f.stiffness));
  return w.bytes();
}

}  // namespace naoloop::lola
