// URDF (common/kinematics/robot_model.cpp): RobotModel::from_urdf_string on the raw text.
#include "fuzz/fuzz_support.h"
#include "kinematics/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  naoloop::fuzz::refuse_or_accept([&] {
    naoloop::kinematics::RobotModel::from_urdf_string(naoloop::fuzz::as_text(data, size), "fuzz.urdf");
  });
  return 0;
}
