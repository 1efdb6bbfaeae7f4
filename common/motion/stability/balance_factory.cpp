// make_balance_controller(): the one table of controller names, and the balance.yaml loader.
#include <functional>
#include <map>

#include "motion/stability/balance_controller.h"
#include "motion/stability/capture_point_controller.h"
#include "motion/stability/mrl_pid_controller.h"
#include "motion/stability/no_balance.h"
#include "motion/stability/torso_p_controller.h"
#include "motion/stability/unsw_gyro_controller.h"
#include "platform/config/yaml_fields.h"
#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"

namespace naoloop::stability {
namespace {

// A controller built from its section of balance.yaml (nullptr when the file has none).
using Factory = std::function<std::unique_ptr<BalanceController>(const config::Fields* section)>;

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> table = {
      {"none",
       [](const config::Fields* section) -> std::unique_ptr<BalanceController> {
         if (section != nullptr) section->allow_only({});
         return std::make_unique<NoBalance>();
       }},
      {"torso_p",
       [](const config::Fields* section) -> std::unique_ptr<BalanceController> {
         return std::make_unique<TorsoPController>(section ? load_torso_p_parameters(*section)
                                                           : TorsoPParameters{});
       }},
      {"unsw",
       [](const config::Fields* section) -> std::unique_ptr<BalanceController> {
         return std::make_unique<UnswGyroController>(section ? load_unsw_gyro_parameters(*section)
                                                             : UnswGyroParameters{});
       }},
      {"mrl",
       [](const config::Fields* section) -> std::unique_ptr<BalanceController> {
         return std::make_unique<MrlPidController>(section ? load_mrl_pid_parameters(*section)
                                                           : MrlPidParameters{});
       }},
      {"ours",
       [](const config::Fields* section) -> std::unique_ptr<BalanceController> {
         return std::make_unique<CapturePointController>(section ? load_capture_point_parameters(*section)
                                                                 : CapturePointParameters{});
       }},
  };
  return table;
}

std::string joined_names() {
  std::string out;
  for (const std::string& n : balance_controller_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

const char* support_foot_name(SupportFoot foot) {
  switch (foot) {
    case SupportFoot::kLeft:
      return "left";
    case SupportFoot::kRight:
      return "right";
    case SupportFoot::kBoth:
      break;
  }
  return "both";
}

const char* motion_mode_name(MotionMode mode) {
  switch (mode) {
    case MotionMode::kWalk:
      return "walk";
    case MotionMode::kKick:
      return "kick";
    case MotionMode::kStand:
      break;
  }
  return "stand";
}

std::vector<std::string> balance_controller_names() {
  std::vector<std::string> names;
  for (const auto& entry : factories()) names.push_back(entry.first);
  return names;
}

std::unique_ptr<BalanceController> make_balance_controller(const std::string& name,
                                                           const std::string& config_path) {
  const auto factory = factories().find(name);
  if (factory == factories().end()) {
    throw util::InputError("balance controller", "",
                           "unknown controller '" + name + "' (known: " + joined_names() + ")");
  }
  const std::string path = config_path.empty() ? util::config_path("motion/balance.yaml") : config_path;
  const config::YamlFile file = config::YamlFile::load(path);
  if (file.empty()) return factory->second(nullptr);
  const config::Fields root = file.root();
  root.allow_only(balance_controller_names());  // a misspelt section is an error, not silently unused
  const std::optional<config::Fields> section = root.optional_map(name);
  return factory->second(section ? &*section : nullptr);
}

}  // namespace naoloop::stability
