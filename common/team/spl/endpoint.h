// A UDP address and port, as flags give them ("127.0.0.1:10005", "10.0.255.255:10005").
#pragma once

#include <cstdint>
#include <string>

namespace naoloop::spl {

struct Endpoint {
  std::string address = "127.0.0.1";  // dotted IPv4
  std::uint16_t port = 0;

  std::string to_string() const { return address + ":" + std::to_string(port); }
  bool operator==(const Endpoint& o) const { return address == o.address && port == o.port; }
};

// Parses "ADDR:PORT" (IPv4, port 1..65535); throws util::InputError naming `flag`.
Endpoint parse_endpoint(const std::string& text, const std::string& flag);

}  // namespace naoloop::spl
