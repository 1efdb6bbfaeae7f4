// The walking engines by name: the one table the stability service, the experiments and the tools
// pick an engine from ("walk2014": motion/walk/walk_engine.h, "preview":
// motion/preview_walk/preview_walk_engine.h), each with its own parameter file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "motion/preview_walk/preview_walk_parameters.h"
#include "motion/walk/walk_parameters.h"
#include "motion/walk/walking_engine.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::walk_engines {

struct EngineFiles {
  std::string walk2014;  // walk.yaml (empty: config/motion/walk.yaml)
  std::string preview;   // preview_walk.yaml (empty: config/motion/preview_walk.yaml)
};

// `model` must outlive the engine. Throws util::InputError for an unknown name (listing the known
// ones) or a bad parameter file (naming the file and the field), std::runtime_error when the stand
// pose is out of the legs' reach.
std::unique_ptr<walk::WalkingEngine> make_walking_engine(const std::string& name,
                                                         const kinematics::NaoModel& model,
                                                         const EngineFiles& files = {});
struct EngineParameters {  // both engines' parameters, as loaded (the experiments change them)
  walk::WalkParameters walk2014 = walk::load_walk_parameters();
  preview_walk::PreviewWalkParameters preview = preview_walk::load_preview_walk_parameters();
};
std::unique_ptr<walk::WalkingEngine> make_walking_engine(const std::string& name,
                                                         const kinematics::NaoModel& model,
                                                         const EngineParameters& parameters);
// Both engines' parameter files, read once (util::InputError naming the file and the field).
EngineParameters load_engine_parameters(const EngineFiles& files);
// Lifts the named engine's forward speed limit to at least max_mps (speed searches).
void lift_forward_limit(const std::string& name, double max_mps, EngineParameters& parameters);
std::vector<std::string> walking_engine_names();  // "walk2014", "preview"
// Throws util::InputError naming the known engines unless `name` is one.
void check_engine_name(const std::string& name, const std::string& source = "--engine");

}  // namespace naoloop::walk_engines
