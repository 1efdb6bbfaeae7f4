find_package(Threads REQUIRED)
naoloop_library(naoloop_util
  SOURCES stop_signal.cpp stop_on_signal.cpp child_process.cpp child_watch.cpp config_dir.cpp exit_codes.cpp application.cpp cli_numbers.cpp bounded_file.cpp
  PUBLIC_LIBS CLI11::CLI11 Threads::Threads)
# The source tree's config/, the default of util::config_dir(): the project's only compile-time path.
set_source_files_properties(config_dir.cpp PROPERTIES COMPILE_DEFINITIONS NAOLOOP_SOURCE_CONFIG_DIR="${NAOLOOP_CONFIG_DIR}")
