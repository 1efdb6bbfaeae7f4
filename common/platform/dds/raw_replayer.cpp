#include "platform/dds/raw_replayer.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>
#include <thread>

#include "platform/dds/participant.h"
#include "platform/dds/raw_recorder.h"
#include "platform/dds/raw_topics.h"
#include "platform/recording/mcap_reader.h"

namespace naoloop::dds {
namespace {

using Clock = std::chrono::steady_clock;

// Sleeps until `deadline` in short steps; false if `stop` said so first.
bool sleep_until(Clock::time_point deadline, const std::function<bool()>& stop) {
  while (Clock::now() < deadline) {
    if (stop()) return false;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(deadline - Clock::now(), std::chrono::milliseconds(20)));
  }
  return !stop();
}

}  // namespace

struct Replayer::Impl {
  std::unique_ptr<recording::McapReader> reader;
  std::unique_ptr<Participant> participant;
  std::map<std::uint16_t, std::unique_ptr<RawWriter>> writers;  // by channel id
  std::map<std::uint16_t, ReplayedTopic> counts;                // by channel id
  std::vector<std::string> topics;
  std::vector<std::string> skipped;
};

Replayer::Replayer(const DdsOptions& dds, ReplayOptions options, const std::string& participant_name)
    : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  if (options_.rate < 0) throw std::invalid_argument("the replay rate must not be negative");
  impl_->reader = std::make_unique<recording::McapReader>(options_.input);
  std::vector<std::string> wanted;
  if (!options_.topics.empty()) {
    for (const auto& spec : select_topics(options_.topics, {})) wanted.emplace_back(spec.name);
  }
  std::vector<std::pair<std::uint16_t, const TopicSpec*>> chosen;
  for (const auto& [id, channel] : impl_->reader->channels()) {
    const TopicSpec* spec = find_topic(channel.topic);
    const recording::Schema* schema = impl_->reader->schema_of(channel);
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), channel.topic) == wanted.end()) continue;
    if (spec == nullptr || spec->name != channel.topic) {
      impl_->skipped.push_back(channel.topic + ": not a project topic");
    } else if (channel.message_encoding != "cdr" || schema == nullptr || schema->name != spec->type_name) {
      impl_->skipped.push_back(channel.topic + ": recorded as " + (schema ? schema->name : std::string("?")) +
                               " in " + channel.message_encoding + ", the topic carries " +
                               std::string(spec->type_name) + " in cdr");
    } else {
      chosen.emplace_back(id, spec);
    }
  }
  impl_->participant = std::make_unique<Participant>(dds, participant_name);
  for (const auto& [id, spec] : chosen) {
    impl_->writers.emplace(id, std::make_unique<RawWriter>(*impl_->participant, *spec));
    ReplayedTopic counts;
    counts.topic = std::string(spec->name);
    counts.type_name = std::string(spec->type_name);
    impl_->counts.emplace(id, counts);
    impl_->topics.push_back(counts.topic);
  }
}

Replayer::~Replayer() {
  impl_->writers.clear();
  impl_->participant.reset();
}

std::vector<std::string> Replayer::topics() const { return impl_->topics; }
const std::vector<std::string>& Replayer::skipped() const { return impl_->skipped; }

ReplayStats Replayer::run(const std::function<bool()>& stop) {
  ReplayStats stats;
  stats.skipped = impl_->skipped;
  auto& writers = impl_->writers;
  // Give discovery a moment, so that the first samples find their readers.
  if (!writers.empty() && options_.wait_for_readers_s > 0) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options_.wait_for_readers_s));
    const auto all_matched = [&] {
      return std::all_of(writers.begin(), writers.end(),
                         [](const auto& w) { return w.second->matched_readers() > 0; });
    };
    while (!all_matched() && Clock::now() < deadline && !stop())
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    // Matching is seen first by the writer; the readers' side follows within a moment.
    sleep_until(Clock::now() + std::chrono::milliseconds(250), stop);
  }
  for (auto& [id, writer] : writers) impl_->counts[id].matched_readers = writer->matched_readers();

  std::vector<std::string> topics = impl_->topics;
  const auto started = Clock::now();
  RawPayload payload;
  bool more = !writers.empty();
  while (more) {
    bool first = true;
    std::uint64_t t0 = 0;
    Clock::time_point pass_start;
    const bool finished =
        impl_->reader->for_each_message_while(topics, [&](const recording::MessageView& view) {
          if (first) {
            first = false;
            t0 = view.log_time_ns;
            pass_start = Clock::now();
          }
          if (options_.rate > 0) {
            const double offset_s =
                static_cast<double>(view.log_time_ns >= t0 ? view.log_time_ns - t0 : 0) * 1e-9;
            const auto due = pass_start + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(offset_s / options_.rate));
            if (!sleep_until(due, stop)) return false;
          } else if (stop()) {
            return false;
          }
          auto writer = writers.find(view.channel->id);
          if (writer == writers.end()) return true;
          payload.cdr.assign(view.data, view.data + view.size);
          auto& counts = impl_->counts[view.channel->id];
          if (writer->second->write(payload)) {
            ++counts.published;
          } else {
            ++counts.failed;
          }
          return true;
        });
    if (!finished) {
      stats.stopped = true;
      break;
    }
    ++stats.passes;
    more = options_.loop && !first && !stop();
    if (options_.loop && stop()) stats.stopped = true;
  }
  stats.duration_s = std::chrono::duration<double>(Clock::now() - started).count();
  // Reliable readers get everything before the writers go away.
  for (auto& [id, writer] : writers) writer->wait_for_acknowledgments(options_.ack_timeout_s);
  for (const auto& [id, counts] : impl_->counts) {
    stats.topics.push_back(counts);
    stats.published += counts.published;
    stats.failed += counts.failed;
  }
  return stats;
}

}  // namespace naoloop::dds
