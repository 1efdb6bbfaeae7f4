// The project's wire types, listed once. Everything that needs "every type" is derived from
// NAOLOOP_WIRE_TYPES: the writer/reader aliases (messages.h), the topic table's type names, fixed
// at compile time by `Topic<T>` (topics.h), the raw-topic table (raw_topics.cpp) and the JSON
// dispatch of `naoloop echo` (json_codec.cpp). A new type is one line here, one IDL struct and one
// `to_json` (json_codec.h); a topic of a type missing here does not compile.
//
// This header is light: it forward-declares the generated classes (idl/*.idl, namespace
// naoloop::msg) and includes none of them.
#pragma once

#include <string_view>

// X(Type): one entry per IDL struct that travels on a topic of its own.
#define NAOLOOP_WIRE_TYPES(X) \
  X(JointState)               \
  X(InertialState)            \
  X(CameraImage)              \
  X(MarkerDetection)          \
  X(CalibrationCommand)       \
  X(CalibrationSample)        \
  X(CalibrationStatus)        \
  X(CalibrationOffsets)       \
  X(JointCommand)             \
  X(FootPressure)             \
  X(WalkRequest)              \
  X(StabilityState)           \
  X(TeamState)                \
  X(TeamDecision)             \
  X(TeamPerception)           \
  X(GameControl)              \
  X(PushCommand)              \
  X(Odometry)                 \
  X(FieldFeatures)            \
  X(RobotPose)                \
  X(BallEstimate)

namespace naoloop::msg {
#define NAOLOOP_DECLARE_WIRE_TYPE(Type) \
  class Type;                           \
  class Type##PubSubType;
NAOLOOP_WIRE_TYPES(NAOLOOP_DECLARE_WIRE_TYPE)
#undef NAOLOOP_DECLARE_WIRE_TYPE
}  // namespace naoloop::msg

namespace naoloop::dds {

// WireType<msg::X>: the registered (IDL scoped) name and the generated PubSubType of a wire type.
// Only the types of the list have one.
template <typename Message>
struct WireType;

#define NAOLOOP_WIRE_TYPE_TRAITS(Type)                               \
  template <>                                                        \
  struct WireType<msg::Type> {                                       \
    using PubSubType = msg::Type##PubSubType;                        \
    static constexpr std::string_view name = "naoloop::msg::" #Type; \
    static constexpr std::string_view short_name = #Type;            \
  };
NAOLOOP_WIRE_TYPES(NAOLOOP_WIRE_TYPE_TRAITS)
#undef NAOLOOP_WIRE_TYPE_TRAITS

// The number of wire types.
#define NAOLOOP_COUNT_WIRE_TYPE(Type) +1
inline constexpr int kNumWireTypes = 0 NAOLOOP_WIRE_TYPES(NAOLOOP_COUNT_WIRE_TYPE);
#undef NAOLOOP_COUNT_WIRE_TYPE

}  // namespace naoloop::dds
