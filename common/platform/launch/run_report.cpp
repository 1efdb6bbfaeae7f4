#include "platform/launch/run_report.h"

#include <fstream>
#include <stdexcept>
#include <thread>

namespace naoloop::launch {

nlohmann::ordered_json to_json(const util::Percentiles& p) {
  return {{"p50", p.p50}, {"p99", p.p99}, {"max", p.max}, {"mean", p.mean}, {"count", p.count}};
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + " was not written");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + " does not parse: " + e.what());
  }
}

nlohmann::ordered_json machine_load() {
  double one = 0, five = 0, fifteen = 0;
  std::ifstream in("/proc/loadavg");
  in >> one >> five >> fifteen;
  return {{"load_1min", one},
          {"load_5min", five},
          {"load_15min", fifteen},
          {"cores", std::thread::hardware_concurrency()}};
}

}  // namespace naoloop::launch
