// Topics chosen by shell globs (fnmatch): "naoloop/camera_*", "joint_state" (a pattern without
// '/' is matched against the short name too).
#pragma once

#include <string>
#include <vector>

#include "platform/dds/topics.h"

namespace naoloop::dds {

// The catalogue's topics matched by any of `globs` (every topic if empty), in catalogue order.
// Throws std::invalid_argument naming a glob that matches no topic, with the topics listed.
std::vector<TopicSpec> topics_matching(const std::vector<std::string>& globs);

}  // namespace naoloop::dds
