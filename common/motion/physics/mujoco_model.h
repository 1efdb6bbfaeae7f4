// A compiled MuJoCo model and its data (the simulation libraries' own: PhysicsRobot, the match world).
// MuJoCo's types are only declared here, so a header that holds one never includes mujoco.h.
//
// step() is one mj_step that refuses to go on from a divergence: MuJoCo resets the state silently when
// the accelerations blow up, and a run must never continue from there (std::runtime_error).
#pragma once

#include <string>

struct mjModel_;
struct mjData_;

namespace naoloop::physics {

class MujocoModel {
 public:
  // Compiles MJCF text (in memory); std::runtime_error with MuJoCo's message when it is rejected.
  explicit MujocoModel(const std::string& mjcf);
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  mjModel_* model() const { return m_; }
  mjData_* data() const { return d_; }
  void step();  // one physics step, checked

 private:
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
};

}  // namespace naoloop::physics
