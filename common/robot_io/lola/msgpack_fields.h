// Reading and writing the fields of a LoLA map with msgpack-c (private to common/robot_io/lola).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <msgpack.hpp>
#include <string>
#include <vector>

#include "robot_io/lola/codec.h"

namespace naoloop::lola::detail {

// The whole of `data` must be one MessagePack map, within LoLA's sizes; else FrameError("").
msgpack::object_handle unpack_map(const std::uint8_t* data, std::size_t size);

// The value of `key` in `map`; FrameError(key) when missing.
const msgpack::object& field(const msgpack::object& map, const char* key);

// A number (any MessagePack integer or float) or FrameError(key) naming the index.
double number(const msgpack::object& value, const char* key, std::size_t index);

// `key` must be an array of exactly `count` values; returns it.
const msgpack::object_array& array_of(const msgpack::object& map, const char* key, std::size_t count);

template <std::size_t N>
std::array<double, N> numbers(const msgpack::object& map, const char* key) {
  const auto& values = array_of(map, key, N);
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = number(values.ptr[i], key, i);
  return out;
}

template <std::size_t N>
std::array<bool, N> booleans(const msgpack::object& map, const char* key) {
  const auto& values = array_of(map, key, N);
  std::array<bool, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    const auto& v = values.ptr[i];
    if (v.type == msgpack::type::BOOLEAN) {
      out[i] = v.via.boolean;
    } else {
      out[i] = number(v, key, i) != 0.0;  // some clients send 0 / 1
    }
  }
  return out;
}

template <std::size_t N>
std::array<std::string, N> strings(const msgpack::object& map, const char* key) {
  const auto& values = array_of(map, key, N);
  std::array<std::string, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    const auto& v = values.ptr[i];
    if (v.type != msgpack::type::STR) {
      throw FrameError(key, "value " + std::to_string(i) + " is not a string");
    }
    out[i].assign(v.via.str.ptr, v.via.str.size);
  }
  return out;
}

// Writes one map; numbers as float32 (as the robot sends them).
class MapWriter {
 public:
  explicit MapWriter(std::uint32_t keys) : packer_(buffer_) { packer_.pack_map(keys); }

  template <std::size_t N>
  void numbers(const char* key, const std::array<double, N>& values) {
    this->key(key);
    packer_.pack_array(static_cast<std::uint32_t>(N));
    for (double v : values) float32(static_cast<float>(v));
  }
  template <std::size_t N>
  void booleans(const char* key, const std::array<bool, N>& values) {
    this->key(key);
    packer_.pack_array(static_cast<std::uint32_t>(N));
    for (bool v : values) v ? packer_.pack_true() : packer_.pack_false();
  }
  template <std::size_t N>
  void strings(const char* key, const std::array<std::string, N>& values) {
    this->key(key);
    packer_.pack_array(static_cast<std::uint32_t>(N));
    for (const auto& v : values) {
      packer_.pack_str(static_cast<std::uint32_t>(v.size()));
      packer_.pack_str_body(v.data(), static_cast<std::uint32_t>(v.size()));
    }
  }
  Bytes bytes() const {
    const auto* begin = reinterpret_cast<const std::uint8_t*>(buffer_.data());
    return Bytes(begin, begin + buffer_.size());
  }

 private:
  // Always float 32 (0xca, big-endian): msgpack-c's pack_float writes whole numbers as integers,
  // which is not the robot's layout.
  void float32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof(bits));
    const char bytes[5] = {static_cast<char>(0xca), static_cast<char>(bits >> 24),
                           static_cast<char>(bits >> 16), static_cast<char>(bits >> 8),
                           static_cast<char>(bits)};
    buffer_.write(bytes, sizeof(bytes));
  }
  void key(const char* name) {
    const auto length = static_cast<std::uint32_t>(std::char_traits<char>::length(name));
    packer_.pack_str(length);
    packer_.pack_str_body(name, length);
  }
  msgpack::sbuffer buffer_;
  msgpack::packer<msgpack::sbuffer> packer_;
};

}  // namespace naoloop::lola::detail
