// MessagePack encoding and decoding of the LoLA frames (frames.h), with msgpack-c (Debian
// libmsgpack-cxx-dev). Every frame is treated as hostile: it must be a map, every key of its kind
// must be there with exactly its number of values of the right type, or FrameError names the key.
// Keys a frame has beyond these are ignored (a newer firmware may add some).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot_io/lola/frames.h"

namespace naoloop::lola {

class FrameError : public std::runtime_error {
 public:
  // key: the offending key ("" for the frame as a whole).
  FrameError(std::string key, const std::string& problem)
      : std::runtime_error(key.empty() ? "LoLA frame: " + problem
                                       : "LoLA frame key '" + key + "': " + problem),
        key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

using Bytes = std::vector<std::uint8_t>;

SensorFrame decode_sensor_frame(const std::uint8_t* data, std::size_t size);
inline SensorFrame decode_sensor_frame(const Bytes& bytes) {
  return decode_sensor_frame(bytes.data(), bytes.size());
}
// The robot's layout: 13 keys in the order of frames.h, numbers as float32.
Bytes encode_sensor_frame(const SensorFrame& frame);

ActuatorFrame decode_actuator_frame(const std::uint8_t* data, std::size_t size);
inline ActuatorFrame decode_actuator_frame(const Bytes& bytes) {
  return decode_actuator_frame(bytes.data(), bytes.size());
}
// 11 keys in alphabetical order, numbers as float32, Sonar as booleans.
Bytes encode_actuator_frame(const ActuatorFrame& frame);

}  // namespace naoloop::lola
