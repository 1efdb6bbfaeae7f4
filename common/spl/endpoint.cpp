#include "spl/endpoint.h"

#include <arpa/inet.h>

#include "util/input_error.h"

namespace naoloop::spl {

Endpoint parse_endpoint(const std::string& text, const std::string& flag) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos)
    throw util::InputError(flag, "", "expected ADDRESS:PORT, got '" + text + "'");
  Endpoint e;
  e.address = text.substr(0, colon);
  in_addr addr{};
  if (::inet_pton(AF_INET, e.address.c_str(), &addr) != 1)
    throw util::InputError(flag, "address", "not an IPv4 address: '" + e.address + "'");
  const std::string port = text.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos)
    throw util::InputError(flag, "port", "not a port number: '" + port + "'");
  const int p = std::stoi(port);
  if (p < 1 || p > 65535) throw util::InputError(flag, "port", "must be 1..65535, got " + port);
  e.port = static_cast<std::uint16_t>(p);
  return e;
}

}  // namespace naoloop::spl
