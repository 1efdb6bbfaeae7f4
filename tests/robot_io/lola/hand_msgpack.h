// MessagePack written by hand from the specification (github.com/msgpack/msgpack/blob/master/spec.md),
// independent of msgpack-c, to check the codec's bytes against.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace naoloop::lola::test {

class HandMsgpack {
 public:
  HandMsgpack& map(std::size_t n) { return byte(static_cast<std::uint8_t>(0x80 | n)); }  // fixmap, n < 16
  HandMsgpack& str(const std::string& s) {  // fixstr, length < 32
    byte(static_cast<std::uint8_t>(0xa0 | s.size()));
    for (char c : s) byte(static_cast<std::uint8_t>(c));
    return *this;
  }
  HandMsgpack& array(std::size_t n) {  // fixarray below 16, else array 16 (0xdc, big-endian length)
    if (n < 16) return byte(static_cast<std::uint8_t>(0x90 | n));
    return byte(0xdc).byte(static_cast<std::uint8_t>(n >> 8)).byte(static_cast<std::uint8_t>(n & 0xff));
  }
  HandMsgpack& f32(float v) {  // float 32: 0xca, IEEE 754 single, big-endian
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    byte(0xca);
    for (int shift = 24; shift >= 0; shift -= 8) byte(static_cast<std::uint8_t>(bits >> shift));
    return *this;
  }
  HandMsgpack& f64(double v) {  // float 64: 0xcb
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    byte(0xcb);
    for (int shift = 56; shift >= 0; shift -= 8) byte(static_cast<std::uint8_t>(bits >> shift));
    return *this;
  }
  HandMsgpack& uint(std::uint8_t v) { return byte(v & 0x7f); }  // positive fixint
  HandMsgpack& boolean(bool v) { return byte(v ? 0xc3 : 0xc2); }
  HandMsgpack& floats(const std::vector<float>& values) {
    array(values.size());
    for (float v : values) f32(v);
    return *this;
  }
  HandMsgpack& byte(std::uint8_t b) {
    bytes_.push_back(b);
    return *this;
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// n values k * step + offset (distinct per key, exact in float32).
inline std::vector<float> ramp(std::size_t n, float offset, float step = 0.25f) {
  std::vector<float> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = offset + step * static_cast<float>(k);
  return v;
}

}  // namespace naoloop::lola::test
