// Pose files (common/calibration/pose_planning/pose_file.cpp): parse_poses_yaml on the raw text.
#include "calibration/pose_planning/pose_file.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  naoloop::fuzz::refuse_or_accept(
      [&] { naoloop::pose_planning::parse_poses_yaml(naoloop::fuzz::as_text(data, size), "fuzz.yaml"); });
  return 0;
}
