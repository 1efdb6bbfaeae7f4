// The Foxglove WebSocket protocol (subprotocol "foxglove.websocket.v1"), server side, as far as a
// read-only server speaks it: what the server sends (serverInfo, advertise, unadvertise, status as
// JSON text; message data as binary frames) and what it reads from clients (subscribe and
// unsubscribe; everything else is refused with a reason).
//
// Binary "message data" frame, little-endian:
//   u8 opcode 0x01 | u32 subscription id | u64 log time ns | payload (the message in its encoding)
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace naoloop::foxglove_ws {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";
inline constexpr std::size_t kMessageDataHeaderBytes = 13;

struct ChannelSpec {
  std::string topic;
  std::string encoding;         // "cdr", "json"
  std::string schema_name;      // "naoloop::msg::JointState", "foxglove.RawImage"
  std::string schema;           // the schema text
  std::string schema_encoding;  // "omgidl", "jsonschema"
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

std::string server_info_json(const std::string& name);
std::string advertise_json(const std::vector<std::pair<std::uint32_t, ChannelSpec>>& channels);
std::string unadvertise_json(const std::vector<std::uint32_t>& channel_ids);
std::string status_json(StatusLevel level, const std::string& message);

std::array<std::uint8_t, kMessageDataHeaderBytes> message_data_header(std::uint32_t subscription_id,
                                                                      std::uint64_t log_time_ns);

// A client message the server acts on.
struct ClientRequest {
  enum class Kind { kSubscribe, kUnsubscribe };
  Kind kind = Kind::kSubscribe;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  // (subscription id, channel id)
  std::vector<std::uint32_t> subscription_ids;                         // to unsubscribe
};

// Why a client message is not acted on; its text goes back in a status message.
class ProtocolError : public std::runtime_error {
 public:
  enum class Kind { kMalformed, kRefused };  // not the protocol / a request a read-only server refuses
  ProtocolError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// A client's text message; throws ProtocolError.
ClientRequest parse_client_text(std::string_view text);

// A client's binary message is never acted on (its only use is publishing); the ProtocolError
// that answers it.
ProtocolError refuse_client_binary(const std::uint8_t* data, std::size_t size);

}  // namespace naoloop::foxglove_ws
