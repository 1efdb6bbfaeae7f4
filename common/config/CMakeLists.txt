# YAML helpers of every config/ loader: typed fields with ranges, unknown keys rejected, InputError;
# json_integer.h (header only): a JSON integer checked against its destination type.
naoloop_library(naoloop_config SOURCES yaml_fields.cpp PUBLIC_LIBS yaml-cpp nlohmann_json::nlohmann_json naoloop_util)
