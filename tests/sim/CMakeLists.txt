if(TARGET naoloop_sim)
  naoloop_test(sim_tests SOURCES template_robot_test.cpp LIBS naoloop_sim LABELS unit)
endif()
