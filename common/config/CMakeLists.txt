# YAML helpers of every config/ loader: typed fields with ranges, unknown keys rejected, InputError.
naoloop_library(naoloop_config SOURCES yaml_fields.cpp PUBLIC_LIBS yaml-cpp naoloop_util)
