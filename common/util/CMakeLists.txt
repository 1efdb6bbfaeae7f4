naoloop_library(naoloop_util SOURCES shutdown_signal.cpp child_process.cpp child_watch.cpp config_dir.cpp)
# The source tree's config/, the default of util::config_dir(): the project's only compile-time path.
set_source_files_properties(config_dir.cpp PROPERTIES COMPILE_DEFINITIONS NAOLOOP_SOURCE_CONFIG_DIR="${NAOLOOP_CONFIG_DIR}")
