#include "platform/dds/topic_glob.h"

#include <fnmatch.h>

#include <stdexcept>

namespace naoloop::dds {
namespace {

bool matches(const std::string& glob, std::string_view topic) {
  const std::string full(topic);
  if (fnmatch(glob.c_str(), full.c_str(), 0) == 0) return true;
  const auto slash = full.rfind('/');
  return glob.find('/') == std::string::npos && slash != std::string::npos &&
         fnmatch(glob.c_str(), full.c_str() + slash + 1, 0) == 0;
}

}  // namespace

std::vector<TopicSpec> topics_matching(const std::vector<std::string>& globs) {
  std::vector<TopicSpec> out;
  for (const auto& spec : topics::kAll) {
    bool chosen = globs.empty();
    for (const auto& glob : globs) chosen = chosen || matches(glob, spec.name);
    if (chosen) out.push_back(spec);
  }
  for (const auto& glob : globs) {
    bool any = false;
    for (const auto& spec : topics::kAll) any = any || matches(glob, spec.name);
    if (!any) {
      std::string names;
      for (const auto& t : topics::kAll) names += "\n  " + std::string(t.name);
      throw std::invalid_argument("--topics: '" + glob +
                                  "' matches no topic; the project's topics are:" + names);
    }
  }
  return out;
}

}  // namespace naoloop::dds
