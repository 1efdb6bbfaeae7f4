#include "robot/sensing/loop_stats.h"

namespace naoloop::sensing {

nlohmann::ordered_json to_json(const util::Percentiles& p) {
  return {{"p50", p.p50}, {"p99", p.p99}, {"max", p.max}, {"mean", p.mean}, {"count", p.count}};
}

nlohmann::ordered_json LoopStats::to_json() const {
  return {{"latency_ms", sensing::to_json(util::percentiles(latency_ms_))},
          {"jitter_ms", sensing::to_json(util::percentiles(jitter_ms_))},
          {"cycles", cycles_},
          {"missed_cycles", missed_},
          {"overruns", overruns_},
          {"cycles_before_first_command", before_first_},
          {"commands", latency_ms_.size()}};
}

}  // namespace naoloop::sensing
