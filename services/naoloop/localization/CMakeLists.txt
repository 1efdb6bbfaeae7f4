# The localization system's commands: bench-localization (the filter against its baselines),
# bench-features (the field feature detector on rendered images).
naoloop_command_library(naoloop_localization_commands
  SOURCES localization_commands.cpp cmd_bench_localization.cpp cmd_bench_features.cpp
  LIBS naoloop_localization_bench naoloop_feature_bench naoloop_kinematics naoloop_camera)
