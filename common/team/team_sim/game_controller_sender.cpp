#include "team/team_sim/game_controller_sender.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "team/spl/udp_socket.h"
#include "team/team_sim/game_controller_feed.h"

namespace naoloop::team_sim {

GameControllerSenderResult send_game_script(
    const GameScript& script, const GameControllerSenderConfig& config, const util::StopSignal& stop,
    const std::function<void(const spl::GameControlData&, double time_s)>& on_packet) {
  if (!(config.period_s > 0.0 && config.period_s <= 60.0))
    throw std::invalid_argument("GameController period must be in (0, 60] s, got " +
                                std::to_string(config.period_s));
  if (config.port < 1 || config.port > 65535)
    throw std::invalid_argument("GameController port must be 1..65535, got " + std::to_string(config.port));
  spl::UdpSocket socket(spl::Endpoint{"127.0.0.1", 0});
  const spl::Endpoint destination{"127.0.0.1", static_cast<std::uint16_t>(config.port)};
  GameControllerModel model(script);
  GameControllerSenderResult result;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  for (std::uint64_t k = 0;; ++k) {
    const double time_s = static_cast<double>(k) * config.period_s;
    if (time_s >= script.duration_s) break;
    const auto due =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_s));
    if (stop.wait_for(due - Clock::now())) {
      result.interrupted = true;
      break;
    }
    model.advance(time_s, false, false);
    const spl::GameControlData packet =
        game_control_packet(model, time_s, config.message_budget, script.duration_s,
                            static_cast<std::uint8_t>(k & 0xff), config.our_team);
    if (socket.send_to(destination, spl::serialise_game_control(packet))) {
      ++result.packets_sent;
    } else {
      ++result.send_failures;
    }
    if (on_packet) on_packet(packet, time_s);
  }
  return result;
}

}  // namespace naoloop::team_sim
