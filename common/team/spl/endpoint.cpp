#include "team/spl/endpoint.h"

#include <arpa/inet.h>

#include "platform/util/input_error.h"
#include "platform/util/integer_text.h"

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
  e.port = util::integer_from_text<std::uint16_t>(text.substr(colon + 1), flag, "port", 1, 65535);
  return e;
}

}  // namespace naoloop::spl
