# Writes OUTPUT: a C++ source defining naoloop::recording::embedded_idl_files() with the text of
# every *.idl file in IDL_DIR. Run at build time (cmake -P) whenever an IDL file changes.
if(NOT IDL_DIR OR NOT OUTPUT)
  message(FATAL_ERROR "embed_idl.cmake needs -DIDL_DIR=... -DOUTPUT=...")
endif()
file(GLOB idl_files ${IDL_DIR}/*.idl)
list(SORT idl_files)
set(delimiter "naoloop_idl")
set(entries "")
foreach(path ${idl_files})
  get_filename_component(name ${path} NAME)
  file(READ ${path} text)
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${path} contains the raw-string delimiter ${delimiter}")
  endif()
  string(APPEND entries "      {\"${name}\", R\"${delimiter}(${text})${delimiter}\"},\n")
endforeach()
set(content "// Generated from ${IDL_DIR} by embed_idl.cmake; do not edit.
#include \"platform/recording/idl_schema.h\"

namespace naoloop::recording {

const std::vector<IdlFile>& embedded_idl_files() {
  static const std::vector<IdlFile> files = {
${entries}  };
  return files;
}

}  // namespace naoloop::recording
")
file(WRITE ${OUTPUT} "${content}")
