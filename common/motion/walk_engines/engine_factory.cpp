#include "motion/walk_engines/engine_factory.h"

#include <algorithm>

#include "motion/preview_walk/preview_walk_engine.h"
#include "motion/walk/walk_engine.h"
#include "platform/util/input_error.h"

namespace naoloop::walk_engines {

std::vector<std::string> walking_engine_names() { return {"walk2014", "preview"}; }

void check_engine_name(const std::string& name, const std::string& source) {
  for (const std::string& known : walking_engine_names()) {
    if (name == known) return;
  }
  std::string list;
  for (const std::string& known : walking_engine_names()) list += (list.empty() ? "" : ", ") + known;
  throw util::InputError(source, "", "unknown walking engine '" + name + "' (known: " + list + ")");
}

std::unique_ptr<walk::WalkingEngine> make_walking_engine(const std::string& name,
                                                         const kinematics::NaoModel& model,
                                                         const EngineParameters& parameters) {
  check_engine_name(name);
  if (name == "preview") return std::make_unique<preview_walk::PreviewWalkEngine>(model, parameters.preview);
  return std::make_unique<walk::WalkEngine>(model, parameters.walk2014);
}

std::unique_ptr<walk::WalkingEngine> make_walking_engine(const std::string& name,
                                                         const kinematics::NaoModel& model,
                                                         const EngineFiles& files) {
  check_engine_name(name);
  return make_walking_engine(name, model, load_engine_parameters(files));
}

EngineParameters load_engine_parameters(const EngineFiles& files) {
  return {walk::load_walk_parameters(files.walk2014),
          preview_walk::load_preview_walk_parameters(files.preview)};
}

void lift_forward_limit(const std::string& name, double max_mps, EngineParameters& parameters) {
  double& limit =
      name == "preview" ? parameters.preview.max_forward_mps : parameters.walk2014.max_forward_mps;
  limit = std::max(limit, max_mps);
}

}  // namespace naoloop::walk_engines
