// One set of YAML helpers for every loader of config/ files (cameras, board, calibration, planner,
// poses, render, detector, simulated robot, offsets).
//
// A loader opens its file with YamlFile::load() and reads each map through a Fields view:
//   required and optional typed fields, numbers always finite and inside a named Range, integers
//   inside [min, max], text from a list of choices, lists with a size range, and allow_only(): the
//   keys of a map outside the allowed list are rejected with that list in the message.
// Every problem is a util::InputError naming the file and the field with its line ("solver.max_iterations
// (line 12): must be an integer in [1, 100000], got 0"); yaml-cpp's own exceptions (BadFile,
// ParserException, BadConversion) never leave this library.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "platform/util/input_error.h"

namespace naoloop::config {

// An allowed interval of a number. Numbers are finite in every range.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range finite() { return {}; }
  static Range positive(double max = std::numeric_limits<double>::infinity()) {
    return {0.0, max, true, false};
  }
  static Range at_least(double min) { return {min, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double min, double max) { return {min, max, false, false}; }

  bool contains(double value) const;
  std::string describe() const;  // "(0, 8192]", "[0, inf)", "any finite number"
};

class Fields;

// A parsed YAML file (or text) with its name, for messages.
class YamlFile {
 public:
  // Throws InputError(path, "", ...) when the file cannot be read or is not valid YAML (with the line).
  static YamlFile load(const std::string& path);
  // The same for text from elsewhere (a message, a string); `source` names it in messages.
  static YamlFile parse(const std::string& text, const std::string& source);

  // The top-level map; InputError if the document is not a map.
  Fields root() const;
  const std::string& source() const { return source_; }
  // True for an empty document (an empty file, or only comments).
  bool empty() const { return !root_ || root_.IsNull(); }

 private:
  YamlFile(YAML::Node root, std::string source) : root_(std::move(root)), source_(std::move(source)) {}
  YAML::Node root_;
  std::string source_;
};

// A map node of a file, read field by field. `path` is the map's place in the file ("solver",
// "poses[3]"), prefixed to field names in messages.
class Fields {
 public:
  // InputError if `node` is not a map.
  Fields(YAML::Node node, std::string source, std::string path = "");

  const std::string& source() const { return source_; }
  const YAML::Node& node() const { return node_; }
  // The full name of a field of this map: "solver.max_iterations".
  std::string name(const std::string& key) const;
  bool has(const std::string& key) const;

  // Rejects every key not in `allowed`, naming it and listing the allowed keys.
  void allow_only(const std::vector<std::string>& allowed) const;

  double number(const std::string& key, const Range& range) const;
  double number_or(const std::string& key, double fallback, const Range& range) const;
  int integer(const std::string& key, int min, int max) const;
  int integer_or(const std::string& key, int fallback, int min, int max) const;
  // A whole number 0..max (counts, versions, time stamps).
  std::uint64_t natural(const std::string& key, std::uint64_t max) const;
  std::uint64_t natural_or(const std::string& key, std::uint64_t fallback, std::uint64_t max) const;
  bool flag(const std::string& key) const;
  bool flag_or(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  // Text that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const;
  // A list of min_count..max_count numbers, each inside `range`.
  std::vector<double> numbers(const std::string& key, std::size_t min_count, std::size_t max_count,
                              const Range& range) const;
  std::vector<double> numbers_or(const std::string& key, const std::vector<double>& fallback,
                                 std::size_t min_count, std::size_t max_count, const Range& range) const;
  std::vector<std::string> texts(const std::string& key, std::size_t min_count, std::size_t max_count,
                                 const std::vector<std::string>& choices) const;

  // A nested map (required, or absent).
  Fields map(const std::string& key) const;
  std::optional<Fields> optional_map(const std::string& key) const;
  // A list of maps ("poses: [{...}, {...}]"), each named "key[i]"; min_count..max_count entries.
  std::vector<Fields> maps(const std::string& key, std::size_t min_count, std::size_t max_count) const;
  // The entries of a map of unknown keys (e.g. parameter names to flags), in file order.
  std::vector<std::string> keys() const;

  // An InputError about `key` of this map ("" for the map itself), with the line of the node.
  util::InputError error(const std::string& key, const std::string& problem) const;

 private:
  YAML::Node required(const std::string& key) const;
  double to_number(const YAML::Node& value, const std::string& field, const Range& range) const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

}  // namespace naoloop::config
