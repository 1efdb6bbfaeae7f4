// What the commands that start processes read back and report: a child's JSON result file, a
// latency distribution as JSON, and the machine's load around a measurement.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "platform/util/percentiles.h"

namespace naoloop::launch {

// A JSON file written by a child (truth, loop stats); throws std::runtime_error naming it if missing.
nlohmann::json read_json_file(const std::string& path);

// {p50, p99, max, mean, count}.
nlohmann::ordered_json to_json(const util::Percentiles& p);

// {load_1min, load_5min, load_15min} from /proc/loadavg, and the count of cores.
nlohmann::ordered_json machine_load();

}  // namespace naoloop::launch
