// Writes the seed inputs of fuzz_game_control and fuzz_team_message (valid packets of each kind,
// with the fuzz targets' leading selector byte): `make_spl_fuzz_seeds tests/fuzz/corpus`. Its output
// is committed; run it again only when a format changes.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "team/spl/game_control_data.h"
#include "team/spl/return_data.h"
#include "team/spl/team_message.h"

namespace {

void write(const std::string& path, std::uint8_t selector, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.put(static_cast<char>(selector));
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_spl_fuzz_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  using namespace naoloop::spl;
  GameControlData gc;
  gc.teams[0].team_number = 5;
  gc.teams[1].team_number = 6;
  gc.teams[0].message_budget = 1200;
  gc.kicking_team = 5;
  write(dir + "/fuzz_game_control/initial.bin", 5, serialise_game_control(gc));
  gc.state = GcState::kPlaying;
  gc.set_play = GcSetPlay::kCornerKick;
  gc.teams[0].players[2].penalty = 5;
  gc.teams[0].players[2].secs_till_unpenalised = 30;
  write(dir + "/fuzz_game_control/playing_penalty.bin", 5, serialise_game_control(gc));
  ReturnData r;
  r.team = 5;
  r.player = 2;
  r.pose_x_mm = -1200.0f;
  r.ball_age_s = 0.4f;
  write(dir + "/fuzz_game_control/return_data.bin", 0x80 | 5, serialise_return_data(r));

  TeamMessage m;
  m.team = 5;
  m.player = 3;
  m.sequence = 77;
  m.x_m = 1.2;
  m.y_m = -0.8;
  m.theta_rad = 0.5;
  m.pose_std_m = 0.1;
  m.intention = 2;
  m.assignment_hash = 0x12345678u;
  write(dir + "/fuzz_team_message/no_ball.bin", 5, encode_team_message(m));
  m.ball_seen = true;
  m.ball_x_m = 2.0;
  m.ball_y_m = 0.3;
  m.ball_age_s = 0.3;
  m.fallen = true;
  write(dir + "/fuzz_team_message/ball_fallen.bin", 5, encode_team_message(m));
  return 0;
}
