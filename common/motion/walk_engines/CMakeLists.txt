# The walking engines by name (no DDS, no MuJoCo).
naoloop_library(naoloop_walk_engines
  SOURCES engine_factory.cpp
  PUBLIC_LIBS naoloop_walk naoloop_preview_walk naoloop_kinematics
  PRIVATE_LIBS naoloop_util)
