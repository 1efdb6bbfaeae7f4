// A path to one numeric value inside a message's JSON view (dds/json_codec.h), for `naoloop bag plot`.
//
//   path      := segment ('.' segment)*
//   segment   := name selector* | selector+
//   selector  := '[' index ']' | '[' key '=' value ']'
//
//   torso_pitch_rad              a member
//   gyro_rad_s[1]                an array element
//   position_rad[3]              the 4th member of a map in its order (joint maps keep the wire
//   position_rad.LShoulderPitch  order of common/platform/robot/nao_joints.h), or the member by name
//   terms[name=pitch_error_rad]  in an array of maps, the one whose `key` is `value`; in a map of
//   terms.pitch_error_rad        named values (StabilityState terms), the value of that name
//
// A value is numeric when it is a JSON number or a boolean (false 0, true 1).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace naoloop::dds {

class FieldPath {
 public:
  // Throws util::InputError(flag) for a path that does not parse ("a..b", "a[", "a[]").
  FieldPath(const std::string& text, const std::string& flag);

  const std::string& text() const { return text_; }
  // The value at the path, if it is there and numeric.
  std::optional<double> number_in(const nlohmann::ordered_json& message) const;
  // The node at the path, or nullptr.
  const nlohmann::ordered_json* find_in(const nlohmann::ordered_json& message) const;

 private:
  struct Step {
    enum class Kind { kMember, kIndex, kMatch } kind;
    std::string name;  // member name, or the key of a match
    std::size_t index = 0;
    std::string value;  // the value of a match
  };
  std::string text_;
  std::vector<Step> steps_;
};

// Every path to a numeric value in `message`, in its order ("a.b", "c[2]"): for messages that name
// the fields a plot can take.
std::vector<std::string> numeric_paths(const nlohmann::ordered_json& message);

}  // namespace naoloop::dds
