#include "msgpack_fields.h"

#include <cstring>

namespace naoloop::lola::detail {
namespace {

// LoLA's largest array has 25 values, its maps 13 keys; strings are ids and key names.
const msgpack::unpack_limit kLimits(/*array=*/64, /*map=*/32, /*str=*/256, /*bin=*/0, /*ext=*/0, /*depth=*/3);

const char* type_name(msgpack::type::object_type type) {
  switch (type) {
    case msgpack::type::NIL:
      return "nil";
    case msgpack::type::BOOLEAN:
      return "a boolean";
    case msgpack::type::STR:
      return "a string";
    case msgpack::type::ARRAY:
      return "an array";
    case msgpack::type::MAP:
      return "a map";
    case msgpack::type::BIN:
      return "binary";
    case msgpack::type::POSITIVE_INTEGER:
    case msgpack::type::NEGATIVE_INTEGER:
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64:
      return "a number";
    default:
      return "another type";
  }
}

}  // namespace

msgpack::object_handle unpack_map(const std::uint8_t* data, std::size_t size) {
  std::size_t offset = 0;
  bool referenced = false;
  msgpack::object_handle handle;
  try {
    handle = msgpack::unpack(reinterpret_cast<const char*>(data), size, offset, referenced, nullptr, nullptr,
                             kLimits);
  } catch (const msgpack::insufficient_bytes&) {
    throw FrameError("", "truncated after " + std::to_string(size) + " bytes");
  } catch (const std::exception& e) {
    throw FrameError("", std::string("not valid MessagePack within LoLA's sizes (") + e.what() + ")");
  }
  if (offset != size) {
    throw FrameError("", std::to_string(size - offset) + " bytes after the end of the map");
  }
  if (handle.get().type != msgpack::type::MAP) {
    throw FrameError("", std::string("is ") + type_name(handle.get().type) + ", not a map");
  }
  return handle;
}

const msgpack::object& field(const msgpack::object& map, const char* key) {
  const std::size_t length = std::strlen(key);
  const auto& m = map.via.map;
  for (std::uint32_t i = 0; i < m.size; ++i) {
    const auto& k = m.ptr[i].key;
    if (k.type == msgpack::type::STR && k.via.str.size == length &&
        std::memcmp(k.via.str.ptr, key, length) == 0) {
      return m.ptr[i].val;
    }
  }
  throw FrameError(key, "missing");
}

double number(const msgpack::object& value, const char* key, std::size_t index) {
  switch (value.type) {
    case msgpack::type::POSITIVE_INTEGER:
      return static_cast<double>(value.via.u64);
    case msgpack::type::NEGATIVE_INTEGER:
      return static_cast<double>(value.via.i64);
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64:
      return value.via.f64;
    default:
      throw FrameError(key,
                       "value " + std::to_string(index) + " is " + type_name(value.type) + ", not a number");
  }
}

const msgpack::object_array& array_of(const msgpack::object& map, const char* key, std::size_t count) {
  const auto& value = field(map, key);
  if (value.type != msgpack::type::ARRAY) {
    throw FrameError(
        key, std::string("is ") + type_name(value.type) + ", not an array of " + std::to_string(count));
  }
  if (value.via.array.size != count) {
    throw FrameError(
        key, "has " + std::to_string(value.via.array.size) + " values, expected " + std::to_string(count));
  }
  return value.via.array;
}

}  // namespace naoloop::lola::detail
