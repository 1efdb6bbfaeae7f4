// A client's message to naoloop view (common/platform/foxglove_ws/protocol.h): every text is either
// a subscribe or unsubscribe request, or refused with a ProtocolError whose status message is valid
// JSON; every binary message is refused. The first byte says which (even: text, odd: binary).
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "platform/foxglove_ws/protocol.h"

namespace {

void check_status_of(const naoloop::foxglove_ws::ProtocolError& error) {
  const auto status = nlohmann::json::parse(
      naoloop::foxglove_ws::status_json(naoloop::foxglove_ws::StatusLevel::kError, error.what()), nullptr,
      false);
  if (status.is_discarded() || status["op"] != "status" || status["level"] != 2) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  if (data[0] % 2 == 1) {
    check_status_of(naoloop::foxglove_ws::refuse_client_binary(data + 1, size - 1));
    return 0;
  }
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const auto request = naoloop::foxglove_ws::parse_client_text(text);
    using Kind = naoloop::foxglove_ws::ClientRequest::Kind;
    if (request.kind == Kind::kSubscribe && !request.subscription_ids.empty()) std::abort();
    if (request.kind == Kind::kUnsubscribe && !request.subscriptions.empty()) std::abort();
  } catch (const naoloop::foxglove_ws::ProtocolError& e) {
    check_status_of(e);
  }
  return 0;
}
