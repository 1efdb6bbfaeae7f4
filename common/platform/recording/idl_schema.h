// The schema text an MCAP channel carries for a project type: OMG IDL (schema encoding "omgidl"),
// self-contained. The project's IDL files use #include and #ifndef guards; readers of "omgidl"
// schemas (Foxglove's parser among them) take one text without a preprocessor, so the files a type
// needs are inlined in dependency order, once each, and every preprocessor line is dropped.
//
// The IDL files are embedded into the binary at build time, so installed tools do not depend on
// the source tree.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace naoloop::recording {

struct IdlFile {
  std::string name;  // as #include names it, e.g. "camera.idl"
  std::string text;
};

// The project's idl/*.idl as they were at build time.
const std::vector<IdlFile>& embedded_idl_files();

// `root` with everything it includes inlined (includes first, each file once) and preprocessor
// lines removed. Throws std::invalid_argument if a file is missing or includes form a cycle.
std::string self_contained_idl(const std::string& root, const std::vector<IdlFile>& files);

// The file that defines `type_name` ("naoloop::msg::JointState": a struct, union or enum named
// JointState); empty if none does.
std::string idl_file_defining(std::string_view type_name, const std::vector<IdlFile>& files);

// self_contained_idl() of the file defining `type_name`; throws std::invalid_argument if none does.
std::string omgidl_schema(std::string_view type_name,
                          const std::vector<IdlFile>& files = embedded_idl_files());

}  // namespace naoloop::recording
