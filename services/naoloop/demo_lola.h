// `naoloop demo --robot-io lola`: the robot side behind a fake LoLA. `naoloop fake-lola --sim` is
// the robot (the calibration template's robot with hidden offsets; it renders and publishes the
// camera images from its true pose and writes the test rig's truth), and the sensing service runs
// `--backend lola` against its socket without cameras, as on a NAO V6. The station sees neither
// the truth nor the fake.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace naoloop::cli {

struct LolaDemoSide {
  std::vector<std::string> fake_args;     // naoloop fake-lola ... (DDS flags still to add)
  std::vector<std::string> sensing_args;  // naoloop-sensing --backend lola ... (DDS flags still to add)
  std::string stats_file;                 // the fake's counts at exit
};

LolaDemoSide lola_demo_side(const std::string& bin, const std::string& robot, std::uint64_t seed,
                            const std::string& truth_file, const std::string& work_dir,
                            const std::string& width, const std::string& height, double backlash_deg);

struct LolaDemoCounts {
  std::uint64_t cycles = 0;  // frames the fake sent to the answering sensing service
  std::uint64_t missed = 0;  // of those, unanswered before the next frame
};
// Throws std::runtime_error when the fake wrote no stats.
LolaDemoCounts read_lola_demo_counts(const std::string& stats_file);

}  // namespace naoloop::cli
