naoloop_test(sim_tests SOURCES template_robot_test.cpp LIBS naoloop_rig naoloop_calibration LABELS unit sim)
naoloop_test(sim_cli_tests SOURCES sim_render_cli_test.cpp LIBS naoloop_util nlohmann_json::nlohmann_json
  LABELS integration sim)
add_dependencies(sim_cli_tests naoloop)
naoloop_test(backlash_calibration_tests SOURCES backlash_calibration_test.cpp
  LIBS naoloop_rig naoloop_calibration naoloop_pose_planning LABELS unit sim calibration)
