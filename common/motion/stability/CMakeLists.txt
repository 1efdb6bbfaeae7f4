# Balance controllers: the plug-in point of the walking engine and its controllers (no DDS, no MuJoCo).
naoloop_library(naoloop_stability
  SOURCES balance_factory.cpp torso_p_controller.cpp unsw_gyro_controller.cpp mrl_pid_controller.cpp
    capture_point_controller.cpp
  PRIVATE_LIBS naoloop_config naoloop_util)
