if(TARGET naoloop_sim)
  naoloop_test(sim_tests SOURCES template_robot_test.cpp LIBS naoloop_sim naoloop_calibration LABELS unit)
  naoloop_test(sim_render_cli_tests SOURCES sim_render_cli_test.cpp LIBS naoloop_util nlohmann_json::nlohmann_json
    LABELS integration)
  add_dependencies(sim_render_cli_tests naoloop)
endif()
