#include "platform/foxglove_ws/protocol.h"

#include <limits>
#include <nlohmann/json.hpp>

namespace naoloop::foxglove_ws {
namespace {

using nlohmann::json;

ProtocolError malformed(const std::string& message) { return {ProtocolError::Kind::kMalformed, message}; }
ProtocolError refused(const std::string& message) { return {ProtocolError::Kind::kRefused, message}; }

std::uint32_t id_field(const json& object, const char* name, const char* where) {
  const auto it = object.find(name);
  if (it == object.end() || !it->is_number_unsigned() ||
      it->get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()) {
    throw malformed(std::string(where) + ": \"" + name + "\" must be an integer from 0 to 4294967295");
  }
  return it->get<std::uint32_t>();
}

const json& array_field(const json& message, const char* name, const std::string& op) {
  const auto it = message.find(name);
  if (it == message.end() || !it->is_array()) throw malformed(op + ": \"" + name + "\" must be an array");
  return *it;
}

ClientRequest parse_subscribe(const json& message) {
  ClientRequest request{ClientRequest::Kind::kSubscribe, {}, {}};
  for (const json& s : array_field(message, "subscriptions", "subscribe")) {
    if (!s.is_object()) throw malformed("subscribe: every subscription must be an object {id, channelId}");
    request.subscriptions.emplace_back(id_field(s, "id", "subscribe"), id_field(s, "channelId", "subscribe"));
  }
  return request;
}

ClientRequest parse_unsubscribe(const json& message) {
  ClientRequest request{ClientRequest::Kind::kUnsubscribe, {}, {}};
  for (const json& id : array_field(message, "subscriptionIds", "unsubscribe")) {
    if (!id.is_number_unsigned() || id.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()) {
      throw malformed("unsubscribe: \"subscriptionIds\" must hold integers from 0 to 4294967295");
    }
    request.subscription_ids.push_back(id.get<std::uint32_t>());
  }
  return request;
}

}  // namespace

std::string server_info_json(const std::string& name) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", json::array()},
              {"supportedEncodings", json::array()},
              {"metadata", json::object()}}
      .dump();
}

std::string advertise_json(const std::vector<std::pair<std::uint32_t, ChannelSpec>>& channels) {
  json list = json::array();
  for (const auto& [id, c] : channels) {
    list.push_back({{"id", id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string unadvertise_json(const std::vector<std::uint32_t>& channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", channel_ids}}.dump();
}

std::string status_json(StatusLevel level, const std::string& message) {
  // dump() with `replace`: a client's invalid UTF-8 quoted back must not make the status invalid.
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

std::array<std::uint8_t, kMessageDataHeaderBytes> message_data_header(std::uint32_t subscription_id,
                                                                      std::uint64_t log_time_ns) {
  std::array<std::uint8_t, kMessageDataHeaderBytes> header{};
  header[0] = 0x01;
  for (int i = 0; i < 4; ++i) header[1 + i] = static_cast<std::uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) header[5 + i] = static_cast<std::uint8_t>(log_time_ns >> (8 * i));
  return header;
}

ClientRequest parse_client_text(std::string_view text) {
  const json message = json::parse(text, nullptr, false);
  if (message.is_discarded()) throw malformed("the message is not JSON");
  if (!message.is_object()) throw malformed("the message is not a JSON object");
  const auto op = message.find("op");
  if (op == message.end() || !op->is_string()) throw malformed("the message has no \"op\" string");
  const std::string name = op->get<std::string>();
  if (name == "subscribe") return parse_subscribe(message);
  if (name == "unsubscribe") return parse_unsubscribe(message);
  if (name == "advertise" || name == "unadvertise") {
    throw refused(name + ": this server is read-only; clients cannot publish");
  }
  for (const char* known :
       {"getParameters", "setParameters", "subscribeParameterUpdates", "unsubscribeParameterUpdates",
        "subscribeConnectionGraph", "unsubscribeConnectionGraph", "fetchAsset"}) {
    if (name == known) throw refused(name + ": not supported by this server");
  }
  throw malformed("unknown op \"" + name.substr(0, 64) + "\"");
}

ProtocolError refuse_client_binary(const std::uint8_t* data, std::size_t size) {
  if (size >= 1 && (data[0] == 0x01 || data[0] == 0x02)) {
    return refused(
        "binary client message: this server is read-only; clients cannot publish or call services");
  }
  return malformed("binary client message with an unknown opcode");
}

}  // namespace naoloop::foxglove_ws
