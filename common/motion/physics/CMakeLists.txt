# The physics-simulated NAO (MuJoCo): model generation, servos, sensors. No DDS.

# Debian 12's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ in mujoco::mujoco's include path, a
# folder of a package it does not depend on (and MuJoCo's headers do not need): keep only the folders
# that exist, so the target is usable without libqhull-dev.
get_target_property(NAOLOOP_MUJOCO_INCLUDES mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(NAOLOOP_MUJOCO_EXISTING_INCLUDES)
foreach(dir IN LISTS NAOLOOP_MUJOCO_INCLUDES)
  if(EXISTS ${dir})
    list(APPEND NAOLOOP_MUJOCO_EXISTING_INCLUDES ${dir})
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${NAOLOOP_MUJOCO_EXISTING_INCLUDES}")

naoloop_library(naoloop_physics
  SOURCES physics_config.cpp link_masses.cpp servo_parameters.cpp sensor_parameters.cpp servo_model.cpp
          torso_angle_filter.cpp fsr_distribution.cpp collision_shapes.cpp mjcf_generator.cpp sensor_model.cpp
          mujoco_model.cpp nao_body.cpp physics_robot.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_robot naoloop_kinematics naoloop_util
  PRIVATE_LIBS naoloop_config mujoco::mujoco)
