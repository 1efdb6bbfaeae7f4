# Calibration poses: pose files, inverse kinematics and visibility checks, observability analysis,
# pose planning and the accuracy benchmark.
naoloop_library(naoloop_pose_planning
  SOURCES pose_file.cpp observability.cpp pose_planner.cpp accuracy_benchmark.cpp backlash_planner.cpp backlash_benchmark.cpp
  PUBLIC_LIBS naoloop_calibration naoloop_kinematics naoloop_robot
  PRIVATE_LIBS naoloop_config naoloop_util nlohmann_json::nlohmann_json)
