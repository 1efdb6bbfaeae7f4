// GameController data v18 and return data v4 (common/team/spl): every input is refused with a reason or
// accepted; an accepted packet serialises back to exactly its bytes. The first byte picks our team
// (0: any game) and which parser, the rest is the packet.
#include <cstdlib>
#include <vector>

#include "team/spl/game_control_data.h"
#include "team/spl/return_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int team = data[0] & 0x7f;
  const std::uint8_t* packet = data + 1;
  const std::size_t length = size - 1;
  if ((data[0] & 0x80) == 0) {
    const auto parsed = naoloop::spl::parse_game_control(packet, length, team);
    if (parsed.ok) {
      const auto again = naoloop::spl::serialise_game_control(parsed.value);
      if (again != std::vector<std::uint8_t>(packet, packet + length)) std::abort();
      if (team != 0 && parsed.value.team(team) == nullptr) std::abort();
    }
  } else {
    const auto parsed = naoloop::spl::parse_return_data(packet, length, team);
    if (parsed.ok) {
      const auto again = naoloop::spl::serialise_return_data(parsed.value);
      if (again != std::vector<std::uint8_t>(packet, packet + length)) std::abort();
    }
  }
  return 0;
}
