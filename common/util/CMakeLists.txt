naoloop_library(naoloop_util SOURCES shutdown_signal.cpp child_process.cpp config_dir.cpp)
