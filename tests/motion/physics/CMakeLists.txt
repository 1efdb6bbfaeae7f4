naoloop_test(physics_tests
  SOURCES physics_model_test.cpp physics_robot_test.cpp physics_parts_test.cpp
  LIBS naoloop_physics naoloop_kinematics naoloop_robot naoloop_util yaml-cpp mujoco::mujoco
  LABELS unit physics)
naoloop_test(physics_cli_tests SOURCES physics_model_cli_test.cpp LIBS naoloop_util LABELS integration physics)
add_dependencies(physics_cli_tests naoloop)
