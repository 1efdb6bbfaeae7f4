#include "motion/stability_control/service_config.h"

#include <algorithm>
#include <filesystem>

#include "motion/stability/balance_controller.h"
#include "motion/walk_engines/engine_factory.h"
#include "platform/config/yaml_fields.h"
#include "platform/util/input_error.h"

namespace naoloop::stability_control {
namespace {

namespace fs = std::filesystem;

bool is_controller_name(const std::string& name) {
  const auto names = stability::balance_controller_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string unknown_controller(const std::string& name) {
  return "unknown balance controller '" + name + "' (known: " + known_controller_names() + ")";
}

// A path from the file: relative to the file's folder; must exist.
std::string parameter_file(const config::Fields& root, const std::string& key, const std::string& file) {
  fs::path path = root.text(key);
  if (path.is_relative()) path = fs::path(file).parent_path() / path;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw root.error(key, "no such file: " + path.string());
  return path.string();
}

}  // namespace

std::string known_controller_names() {
  std::string out;
  for (const std::string& n : stability::balance_controller_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void check_controller_name(const std::string& name, const std::string& source) {
  if (!is_controller_name(name)) throw util::InputError(source, "", unknown_controller(name));
}

void apply_config_file(const std::string& path, const GivenOnCommandLine& given, StabilityConfig& config) {
  const config::YamlFile file = config::YamlFile::load(path);
  if (file.empty()) return;
  const config::Fields root = file.root();
  root.allow_only(
      {"engine", "controller", "rate_hz", "walk_config", "preview_config", "balance_config", "duration_s"});
  if (!given.engine && root.has("engine")) {
    config.engine = root.choice("engine", walk_engines::walking_engine_names());
  }
  if (!given.controller && root.has("controller")) {
    config.controller = root.text("controller");
    if (!is_controller_name(config.controller))
      throw root.error("controller", unknown_controller(config.controller));
  }
  if (!given.rate_hz && root.has("rate_hz"))
    config.rate_hz = root.number("rate_hz", config::Range::closed(1, 1000));
  if (!given.walk_config && root.has("walk_config"))
    config.walk_config = parameter_file(root, "walk_config", path);
  if (!given.preview_config && root.has("preview_config"))
    config.preview_config = parameter_file(root, "preview_config", path);
  if (!given.balance_config && root.has("balance_config")) {
    config.balance_config = parameter_file(root, "balance_config", path);
  }
  if (!given.duration_s && root.has("duration_s")) {
    config.duration_s = root.number("duration_s", config::Range::at_least(0));
  }
}

}  // namespace naoloop::stability_control
