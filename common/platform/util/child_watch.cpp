#include "platform/util/child_watch.h"

namespace naoloop::util {

void ChildWatch::add(const std::string& name, ChildProcess& child) { children_.push_back({name, &child}); }

std::optional<std::string> ChildWatch::first_ended() {
  for (auto& watched : children_) {
    const std::string how = watched.child->how_it_ended();
    if (!how.empty()) return watched.name + " (pid " + std::to_string(watched.child->pid()) + ") " + how;
  }
  return std::nullopt;
}

}  // namespace naoloop::util
