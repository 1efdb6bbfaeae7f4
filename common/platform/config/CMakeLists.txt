# YAML helpers of every config/ loader: typed fields with ranges, unknown keys rejected, InputError;
# json_integer.h (header only): a JSON integer checked against its destination type;
# and the one check of XML text (UTF-8, no NUL, well-formed, bounded) before any XML parser.
find_package(tinyxml2 REQUIRED)  # libtinyxml2-dev (also Fast DDS's XML parser)
naoloop_library(naoloop_config SOURCES yaml_fields.cpp xml_text.cpp
  PUBLIC_LIBS yaml-cpp nlohmann_json::nlohmann_json naoloop_util
  PRIVATE_LIBS tinyxml2::tinyxml2)
