naoloop_library(naoloop_offsets SOURCES robot_offsets.cpp offsets_archive.cpp wear_history.cpp
  PUBLIC_LIBS naoloop_robot PRIVATE_LIBS naoloop_config yaml-cpp)
