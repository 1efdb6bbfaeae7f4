#include "demo_lola.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace naoloop::cli {

LolaDemoSide lola_demo_side(const std::string& bin, const std::string& robot, std::uint64_t seed,
                            const std::string& truth_file, const std::string& work_dir,
                            const std::string& width, const std::string& height, double backlash_deg) {
  LolaDemoSide side;
  const std::string socket = work_dir + "/robocup";
  side.stats_file = work_dir + "/fake-lola.json";
  side.fake_args = {bin + "/naoloop",
                    "fake-lola",
                    "--socket",
                    socket,
                    "--sim",
                    "--robot",
                    robot,
                    "--body-id",
                    robot,
                    "--seed",
                    std::to_string(seed),
                    "--truth-out",
                    truth_file,
                    "--image-width",
                    width,
                    "--image-height",
                    height,
                    "--backlash-deg",
                    std::to_string(backlash_deg),
                    "--stats-out",
                    side.stats_file,
                    "--record-out",
                    work_dir + "/lola-answers.msgpack"};
  side.sensing_args = {bin + "/naoloop-sensing",
                       "--backend",
                       "lola",
                       "--lola-socket",
                       socket,
                       "--robot",
                       robot,
                       "--config-dir",
                       work_dir + "/robot",
                       "--loop-stats-out",
                       work_dir + "/sensing-lola.json"};
  return side;
}

LolaDemoCounts read_lola_demo_counts(const std::string& stats_file) {
  std::ifstream in(stats_file);
  if (!in) throw std::runtime_error("the fake LoLA wrote no counts to " + stats_file);
  const auto doc = nlohmann::json::parse(in);
  return {doc.at("answered").get<std::uint64_t>() + doc.at("missed_cycles").get<std::uint64_t>(),
          doc.at("missed_cycles").get<std::uint64_t>()};
}

}  // namespace naoloop::cli
