// Little-endian reading and writing of fixed layouts, one byte at a time: no struct is read by
// casting bytes, so the host's padding, alignment and byte order never matter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace naoloop::spl {

// Reads from a buffer whose length the caller has already checked; reading past the end is a
// programming error caught by `overrun()` (every read then returns 0).
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t u8() { return take(1) ? data_[pos_ - 1] : 0; }
  std::uint16_t u16() {
    if (!take(2)) return 0;
    return static_cast<std::uint16_t>(data_[pos_ - 2] | (data_[pos_ - 1] << 8));
  }
  std::int16_t i16() {
    const std::uint16_t u = u16();
    return static_cast<std::int16_t>(u >= 0x8000u ? static_cast<int>(u) - 0x10000 : static_cast<int>(u));
  }
  std::uint32_t u32() {
    if (!take(4)) return 0;
    return static_cast<std::uint32_t>(data_[pos_ - 4]) | (static_cast<std::uint32_t>(data_[pos_ - 3]) << 8) |
           (static_cast<std::uint32_t>(data_[pos_ - 2]) << 16) |
           (static_cast<std::uint32_t>(data_[pos_ - 1]) << 24);
  }
  // IEEE 754 binary32 as the robots' x86 and ARM hosts store it.
  float f32() {
    const std::uint32_t bits = u32();
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof(value));
    return value;
  }
  std::size_t position() const { return pos_; }
  bool overrun() const { return overrun_; }

 private:
  bool take(std::size_t n) {
    if (size_ - pos_ < n || pos_ > size_) {
      overrun_ = true;
      return false;
    }
    pos_ += n;
    return true;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool overrun_ = false;
};

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) {
    bytes_.push_back(static_cast<std::uint8_t>(v & 0xffu));
    bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xffu));
  }
  void f32(float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    u32(bits);
  }
  void chars(const char* text, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) bytes_.push_back(static_cast<std::uint8_t>(text[i]));
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

}  // namespace naoloop::spl
