#include "motion/physics/mujoco_model.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace naoloop::physics {
namespace {

// MuJoCo's warnings go to stderr (its default also writes MUJOCO_LOG.TXT into the working directory);
// the run itself checks the warning counters after each step.
void warn_to_stderr(const char* message) { std::fprintf(stderr, "MuJoCo: %s\n", message); }

mjModel* compile(const std::string& xml) {
  mju_user_warning = warn_to_stderr;
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "naoloop_nao.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot hold the generated model in memory");
  }
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr)
    throw std::runtime_error(std::string("MuJoCo rejected the generated model: ") + error);
  return model;
}

}  // namespace

MujocoModel::MujocoModel(const std::string& mjcf) : m_(compile(mjcf)), d_(mj_makeData(m_)) {}

MujocoModel::~MujocoModel() {
  if (d_ != nullptr) mj_deleteData(d_);
  if (m_ != nullptr) mj_deleteModel(m_);
}

void MujocoModel::step() {
  mj_step(m_, d_);
  for (int warning : {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS}) {
    if (d_->warning[warning].number > 0) {
      throw std::runtime_error("physics diverged at t = " + std::to_string(d_->time) + " s (MuJoCo warning " +
                               std::to_string(warning) + ")");
    }
  }
}

}  // namespace naoloop::physics
