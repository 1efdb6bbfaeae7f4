// Replays an MCAP recording onto the DDS domain: every recorded channel that is one of the
// project's topics, with its recorded type, is republished on that topic with the topic's writer
// profile, the CDR bytes exactly as recorded, at the recorded pace (log-time gaps) or faster.
// Services and `naoloop echo` see the recorded traffic as if it were live.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "platform/dds/dds_options.h"

namespace naoloop::dds {

struct ReplayOptions {
  std::string input;
  double rate = 1.0;                // 2: twice as fast; 0: as fast as the writers take the samples
  std::vector<std::string> topics;  // full or short names; empty: every recorded project topic
  bool loop = false;                // start over at the end until stopped
  double wait_for_readers_s = 2.0;  // before publishing, wait this long at most for every writer to match
  double ack_timeout_s = 5.0;       // at the end, wait this long at most for reliable readers to acknowledge
};

struct ReplayedTopic {
  std::string topic;
  std::string type_name;
  std::uint64_t published = 0;
  std::uint64_t failed = 0;  // samples the writer refused (e.g. a reliable history that stayed full)
  int matched_readers = 0;   // when publishing started
};

struct ReplayStats {
  std::vector<ReplayedTopic> topics;
  std::vector<std::string> skipped;  // recorded channels that are not replayed, with the reason
  std::uint64_t published = 0;
  std::uint64_t failed = 0;
  unsigned passes = 0;      // complete passes over the file
  double duration_s = 0.0;  // wall time spent publishing
  bool stopped = false;     // `stop` ended the replay
};

class Replayer {
 public:
  // Opens the file (McapError if it is not a finished MCAP file), picks the channels to replay
  // (std::invalid_argument for an unknown topic name) and creates one writer per channel.
  Replayer(const DdsOptions& dds, ReplayOptions options,
           const std::string& participant_name = "naoloop-replay");
  ~Replayer();
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;

  // Channels that will be replayed (topic names) and those skipped.
  std::vector<std::string> topics() const;
  const std::vector<std::string>& skipped() const;

  // Publishes until the file ends (or, with loop, until stopped); `stop` is polled between samples
  // and while waiting.
  ReplayStats run(const std::function<bool()>& stop = [] { return false; });

 private:
  struct Impl;
  ReplayOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naoloop::dds
