#include "platform/config/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace naoloop::config {
namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
}

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

bool Range::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (min_open ? !(value > min) : !(value >= min)) return false;
  if (max_open ? !(value < max) : !(value <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (!low && !high) return "any finite number";
  if (!high) return std::string(min_open ? "greater than " : "at least ") + format_number(min);
  if (!low) return std::string(max_open ? "less than " : "at most ") + format_number(max);
  return std::string("in ") + (min_open ? "(" : "[") + format_number(min) + ", " + format_number(max) +
         (max_open ? ")" : "]");
}

YamlFile YamlFile::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw util::InputError(path, "", "cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

YamlFile YamlFile::parse(const std::string& text, const std::string& source) {
  try {
    return YamlFile(YAML::Load(text), source);
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.line >= 0 ? " at line " + std::to_string(e.mark.line + 1) : "";
    throw util::InputError(source, "", "not valid YAML" + where + ": " + e.msg);
  }
}

Fields YamlFile::root() const {
  if (!root_.IsMap()) throw util::InputError(source_, "", "expected a map of fields at the top level");
  return Fields(root_, source_);
}

Fields::Fields(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {
  if (!node_.IsMap()) throw error("", "must be a map of fields");
}

std::string Fields::name(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

util::InputError Fields::error(const std::string& key, const std::string& problem) const {
  // (No YAML::Node is assigned here: assigning one overwrites the node it refers to.)
  const bool at_key = !key.empty() && node_.IsMap() && node_[key];
  return util::InputError(source_, name(key) + line_of(at_key ? node_[key] : node_), problem);
}

bool Fields::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

void Fields::allow_only(const std::vector<std::string>& allowed) const {
  for (const auto& entry : node_) {
    std::string key;
    try {
      key = entry.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw error("", "has a key that is not text" + line_of(entry.first));
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw util::InputError(source_, name(key) + line_of(entry.first),
                             "unknown key (allowed: " + list(allowed) + ")");
    }
  }
}

YAML::Node Fields::required(const std::string& key) const {
  const YAML::Node value = node_[key];
  if (!value) throw error("", "missing field '" + key + "'");
  return value;
}

double Fields::to_number(const YAML::Node& value, const std::string& field, const Range& range) const {
  double out = 0.0;
  bool ok = value.IsScalar();
  if (ok) {
    try {
      out = value.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  const std::string where = name(field) + line_of(value);
  if (!ok) throw util::InputError(source_, where, "must be a number");
  if (!std::isfinite(out))
    throw util::InputError(source_, where, "must be finite, got " + format_number(out));
  if (!range.contains(out)) {
    throw util::InputError(source_, where, "must be " + range.describe() + ", got " + format_number(out));
  }
  return out;
}

double Fields::number(const std::string& key, const Range& range) const {
  return to_number(required(key), key, range);
}

double Fields::number_or(const std::string& key, double fallback, const Range& range) const {
  return has(key) ? number(key, range) : fallback;
}

int Fields::integer(const std::string& key, int min, int max) const {
  const YAML::Node value = required(key);
  long long out = 0;
  bool ok = value.IsScalar();
  if (ok) {
    try {
      out = value.as<long long>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!ok) throw error(key, "must be an integer in " + range);
  if (out < min || out > max)
    throw error(key, "must be an integer in " + range + ", got " + std::to_string(out));
  return static_cast<int>(out);
}

int Fields::integer_or(const std::string& key, int fallback, int min, int max) const {
  return has(key) ? integer(key, min, max) : fallback;
}

std::uint64_t Fields::natural(const std::string& key, std::uint64_t max) const {
  const YAML::Node value = required(key);
  std::uint64_t out = 0;
  bool ok = value.IsScalar() && !value.Scalar().empty() && value.Scalar()[0] != '-';
  if (ok) {
    try {
      out = value.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  const std::string range = "[0, " + std::to_string(max) + "]";
  if (!ok) throw error(key, "must be a whole number in " + range);
  if (out > max) throw error(key, "must be a whole number in " + range + ", got " + std::to_string(out));
  return out;
}

std::uint64_t Fields::natural_or(const std::string& key, std::uint64_t fallback, std::uint64_t max) const {
  return has(key) ? natural(key, max) : fallback;
}

bool Fields::flag(const std::string& key) const {
  const YAML::Node value = required(key);
  try {
    if (value.IsScalar()) return value.as<bool>();
  } catch (const YAML::Exception&) {
  }
  throw error(key, "must be true or false");
}

bool Fields::flag_or(const std::string& key, bool fallback) const { return has(key) ? flag(key) : fallback; }

std::string Fields::text(const std::string& key) const {
  const YAML::Node value = required(key);
  if (!value.IsScalar()) throw error(key, "must be text");
  return value.Scalar();
}

std::string Fields::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string Fields::choice(const std::string& key, const std::vector<std::string>& choices) const {
  const std::string value = text(key);
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    throw error(key, "must be one of " + list(choices) + ", got '" + value + "'");
  }
  return value;
}

std::string Fields::choice_or(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& choices) const {
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> Fields::numbers(const std::string& key, std::size_t min_count, std::size_t max_count,
                                    const Range& range) const {
  const YAML::Node value = required(key);
  const std::string count = min_count == max_count
                                ? std::to_string(min_count)
                                : std::to_string(min_count) + ".." + std::to_string(max_count);
  if (!value.IsSequence() || value.size() < min_count || value.size() > max_count) {
    throw error(key, "must be a list of " + count + " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(to_number(value[i], key + "[" + std::to_string(i) + "]", range));
  }
  return out;
}

std::vector<double> Fields::numbers_or(const std::string& key, const std::vector<double>& fallback,
                                       std::size_t min_count, std::size_t max_count,
                                       const Range& range) const {
  return has(key) ? numbers(key, min_count, max_count, range) : fallback;
}

std::vector<std::string> Fields::texts(const std::string& key, std::size_t min_count, std::size_t max_count,
                                       const std::vector<std::string>& choices) const {
  const YAML::Node value = required(key);
  if (!value.IsSequence() || value.size() < min_count || value.size() > max_count) {
    throw error(key, "must be a list of " + std::to_string(min_count) + ".." + std::to_string(max_count) +
                         " of " + list(choices));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item = value[i].IsScalar() ? value[i].Scalar() : std::string();
    if (std::find(choices.begin(), choices.end(), item) == choices.end()) {
      throw util::InputError(source_, name(key + "[" + std::to_string(i) + "]") + line_of(value[i]),
                             "must be one of " + list(choices));
    }
    out.push_back(item);
  }
  return out;
}

Fields Fields::map(const std::string& key) const { return Fields(required(key), source_, name(key)); }

std::optional<Fields> Fields::optional_map(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return map(key);
}

std::vector<Fields> Fields::maps(const std::string& key, std::size_t min_count, std::size_t max_count) const {
  const YAML::Node value = required(key);
  if (!value.IsSequence() || value.size() < min_count || value.size() > max_count) {
    throw error(
        key, "must be a list of " + std::to_string(min_count) + ".." + std::to_string(max_count) + " maps");
  }
  std::vector<Fields> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.emplace_back(value[i], source_, name(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> Fields::keys() const {
  std::vector<std::string> out;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) throw error("", "has a key that is not text" + line_of(entry.first));
    out.push_back(entry.first.Scalar());
  }
  return out;
}

}  // namespace naoloop::config
