# Starting the project's processes from the command side: one typed launch specification per service
# (its options, argv()), the run's recording, where the executables are, and what a run's children
# leave behind. No DDS (the DdsOptions struct only).
naoloop_library(naoloop_launch
  SOURCES executable_dir.cpp service_launch.cpp run_recording.cpp run_report.cpp
  PUBLIC_LIBS naoloop_util nlohmann_json::nlohmann_json)
