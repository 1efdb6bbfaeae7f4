# The robot's commands: fake-lola (a NAO V6's LoLA socket, services/robot/sensing/fake_lola.h).
naoloop_command_library(naoloop_robot_commands
  SOURCES robot_commands.cpp cmd_fake_lola.cpp
  LIBS naoloop_sensing_app naoloop_sensing_fakes naoloop_dds)
