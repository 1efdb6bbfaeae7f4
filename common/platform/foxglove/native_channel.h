// A Foxglove-native channel: a topic whose messages are JSON documents of one of Foxglove's
// schemas (foxglove.RawImage, foxglove.SceneUpdate, ...) or of a naoloop JSON schema, which
// Foxglove's panels show without set-up. Message encoding "json", schema encoding "jsonschema".
#pragma once

#include <string>

namespace naoloop::foxglove {

inline constexpr const char* kJsonEncoding = "json";
inline constexpr const char* kJsonSchemaEncoding = "jsonschema";

struct NativeChannel {
  std::string topic;        // e.g. "foxglove/camera/nao-7/top/image"
  std::string schema_name;  // e.g. "foxglove.RawImage"
  std::string schema;       // the JSON schema text

  bool operator==(const NativeChannel& other) const {
    return topic == other.topic && schema_name == other.schema_name;
  }
};

// One converted message: its channel and its JSON text.
struct NativeMessage {
  const NativeChannel* channel = nullptr;  // owned by the converter, valid while it lives
  std::string json;
};

}  // namespace naoloop::foxglove
