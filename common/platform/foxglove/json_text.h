// The text of a native message's JSON. Strings come off the wire (robot ids, status messages,
// parameter names) and need not be valid UTF-8: invalid bytes become U+FFFD instead of an
// exception, so a hostile sample can neither stop a conversion nor make invalid JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace naoloop::foxglove {

template <typename Json>
std::string json_text(const Json& document) {
  return document.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace naoloop::foxglove
