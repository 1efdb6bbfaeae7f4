// JSON views of the team topics (idl/team.idl), for `naoloop echo` and tests.
#pragma once

#include <nlohmann/json.hpp>

#include "platform/dds/messages.h"

namespace naoloop::dds {

const char* team_role_name(msg::TeamRole role);  // "GoalKeeper", ..., "None" (common/team/core's names)
nlohmann::ordered_json to_json(const msg::TeamState& m);
nlohmann::ordered_json to_json(const msg::TeamDecision& m);
nlohmann::ordered_json to_json(const msg::TeamPerception& m);
nlohmann::ordered_json to_json(const msg::GameControl& m);

}  // namespace naoloop::dds
