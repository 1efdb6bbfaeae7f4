#include "platform/recording/idl_schema.h"

#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace naoloop::recording {
namespace {

const IdlFile* find_file(const std::string& name, const std::vector<IdlFile>& files) {
  for (const auto& f : files) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

bool is_preprocessor_line(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first != std::string::npos && line[first] == '#';
}

// The file names in `#include "x.idl"` / `#include <x.idl>` lines, in order.
std::vector<std::string> includes_of(const std::string& text) {
  static const std::regex include_line(R"re(^\s*#\s*include\s*["<]([^">]+)[">])re");
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  std::smatch match;
  while (std::getline(in, line)) {
    if (std::regex_search(line, match, include_line)) out.push_back(match[1]);
  }
  return out;
}

}  // namespace

std::string self_contained_idl(const std::string& root, const std::vector<IdlFile>& files) {
  std::vector<const IdlFile*> order;
  std::set<std::string> done;
  std::set<std::string> visiting;
  std::function<void(const std::string&)> visit = [&](const std::string& name) {
    if (done.count(name) != 0) return;
    if (!visiting.insert(name).second) throw std::invalid_argument("IDL include cycle through " + name);
    const IdlFile* file = find_file(name, files);
    if (file == nullptr) throw std::invalid_argument("IDL file " + name + " not found");
    for (const auto& included : includes_of(file->text)) visit(included);
    visiting.erase(name);
    done.insert(name);
    order.push_back(file);
  };
  visit(root);

  std::string out;
  for (const IdlFile* file : order) {
    out += "// ---- " + file->name + " ----\n";
    std::istringstream in(file->text);
    std::string line;
    while (std::getline(in, line)) {
      if (!is_preprocessor_line(line)) out += line + "\n";
    }
  }
  return out;
}

std::string idl_file_defining(std::string_view type_name, const std::vector<IdlFile>& files) {
  const auto colons = type_name.rfind("::");
  const std::string name(colons == std::string_view::npos ? type_name : type_name.substr(colons + 2));
  const std::regex definition("\\b(struct|union|enum)\\s+" + name + "\\s*[{:]");
  for (const auto& f : files) {
    if (std::regex_search(f.text, definition)) return f.name;
  }
  return {};
}

std::string omgidl_schema(std::string_view type_name, const std::vector<IdlFile>& files) {
  const std::string file = idl_file_defining(type_name, files);
  if (file.empty()) throw std::invalid_argument("no IDL file defines " + std::string(type_name));
  return self_contained_idl(file, files);
}

}  // namespace naoloop::recording
