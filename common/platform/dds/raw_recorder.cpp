#include "platform/dds/raw_recorder.h"

#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "platform/dds/participant.h"
#include "platform/dds/raw_topics.h"
#include "platform/foxglove/native_recording.h"
#include "platform/recording/idl_schema.h"

namespace naoloop::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string guid_string(const rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

std::uint64_t realtime_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

const char* reliability_name(fdds::ReliabilityQosPolicyKind kind) {
  return kind == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
}

const char* durability_name(fdds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case fdds::VOLATILE_DURABILITY_QOS:
      return "VOLATILE";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS:
      return "TRANSIENT_LOCAL";
    case fdds::TRANSIENT_DURABILITY_QOS:
      return "TRANSIENT";
    case fdds::PERSISTENT_DURABILITY_QOS:
      return "PERSISTENT";
  }
  return "UNKNOWN";
}

// The QoS each writer announced in discovery, by writer GUID.
class WriterQosBook : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const std::string guid = guid_string(info.info.guid());
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER)
      return;  // kept: samples may still be queued
    const auto& qos = info.info.m_qos;
    writers_[guid] = {
        {"reliability", reliability_name(qos.m_reliability.kind)},
        {"durability", durability_name(qos.m_durability.kind)},
        {"ownership", qos.m_ownership.kind == fdds::EXCLUSIVE_OWNERSHIP_QOS ? "EXCLUSIVE" : "SHARED"}};
  }

  // The announced QoS of `guid`, or an empty map if it was never discovered.
  std::map<std::string, std::string> qos_of(const std::string& guid) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = writers_.find(guid);
    return it == writers_.end() ? std::map<std::string, std::string>{} : it->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::map<std::string, std::string>> writers_;
};

}  // namespace

std::vector<TopicSpec> select_topics(const std::vector<std::string>& include,
                                     const std::vector<std::string>& exclude) {
  const auto resolve = [](const std::string& name) {
    const TopicSpec* spec = find_topic(name);
    if (spec == nullptr) {
      std::string names;
      for (const auto& t : topics::kAll) names += "\n  " + std::string(t.name);
      throw std::invalid_argument("unknown topic '" + name + "'; the project's topics are:" + names);
    }
    return spec;
  };
  std::set<std::string_view> excluded;
  for (const auto& name : exclude) excluded.insert(resolve(name)->name);
  std::vector<TopicSpec> out;
  std::set<std::string_view> chosen;
  if (include.empty()) {
    for (const auto& spec : topics::kAll) chosen.insert(spec.name);
  } else {
    for (const auto& name : include) chosen.insert(resolve(name)->name);
  }
  for (const auto& spec : topics::kAll) {
    if (chosen.count(spec.name) != 0 && excluded.count(spec.name) == 0) out.push_back(spec);
  }
  return out;
}

struct Recorder::Item {
  std::size_t topic = 0;
  RawPayload payload;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::uint32_t sequence = 0;
  std::string writer_guid;
};

struct Recorder::TopicState {
  TopicSpec spec;
  std::atomic<bool> reliable{true};  // until the reader exists: wait for room rather than drop
  std::unique_ptr<RawReader> reader;
  std::atomic<std::uint64_t> received{0};
  std::atomic<std::uint64_t> dropped{0};
  std::atomic<std::uint64_t> written{0};
  std::uint16_t channel_id = 0;  // writer thread only; 0 until the first sample
};

struct Recorder::Impl {
  WriterQosBook qos_book;  // outlives the participant that calls it
  std::unique_ptr<recording::McapWriter> mcap;
  std::map<std::string, std::uint16_t> schema_ids;    // writer thread only
  std::unique_ptr<foxglove::NativeRecording> native;  // writer thread only; with options.foxglove_native
  std::unique_ptr<Participant> participant;
  std::vector<std::unique_ptr<TopicState>> topics;

  mutable std::mutex mutex;
  std::condition_variable wake_writer;
  std::condition_variable room;
  std::deque<Item> queue;
  std::size_t queued_bytes = 0;
  bool stop_writer = false;
  std::string error;
  std::thread writer;
};

Recorder::Recorder(const DdsOptions& dds, RecorderOptions options, const std::string& participant_name)
    : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  std::vector<TopicSpec> specs;
  for (const auto& spec : select_topics(options_.topics, options_.exclude)) {
    if (has_raw_type(spec.type_name)) {
      specs.push_back(spec);
    } else {
      skipped_.push_back(std::string(spec.name) + ": type " + std::string(spec.type_name) +
                         " has no raw type");
    }
  }
  if (specs.empty()) throw std::invalid_argument("no topic left to record");
  impl_->mcap = std::make_unique<recording::McapWriter>(options_.output, options_.mcap);
  file_bytes_ = impl_->mcap->size_estimate();
  if (options_.foxglove_native) impl_->native = std::make_unique<foxglove::NativeRecording>(*impl_->mcap);
  impl_->writer = std::thread([this] { writer_loop(); });
  try {
    impl_->participant = std::make_unique<Participant>(dds, participant_name, &impl_->qos_book);
    for (const auto& spec : specs) {
      auto state = std::make_unique<TopicState>();
      state->spec = spec;
      impl_->topics.push_back(std::move(state));
    }
    for (std::size_t i = 0; i < impl_->topics.size(); ++i) {
      TopicState& state = *impl_->topics[i];
      state.reader = std::make_unique<RawReader>(
          *impl_->participant, state.spec, [this, i](RawPayload& payload, const fdds::SampleInfo& info) {
            Item item;
            item.topic = i;
            item.payload.cdr = std::move(payload.cdr);
            item.log_time_ns = to_ns(info.reception_timestamp);
            if (item.log_time_ns == 0) item.log_time_ns = realtime_ns();
            item.publish_time_ns = to_ns(info.source_timestamp);
            if (item.publish_time_ns == 0) item.publish_time_ns = item.log_time_ns;
            item.sequence = info.sample_identity.sequence_number().low;
            item.writer_guid = guid_string(info.sample_identity.writer_guid());
            enqueue(i, std::move(item), impl_->topics[i]->reliable);
          });
      state.reliable = state.reader->get().get_qos().reliability().kind == fdds::RELIABLE_RELIABILITY_QOS;
    }
  } catch (...) {
    // Leave no file behind for a recording that never started.
    try {
      close();
    } catch (const std::exception&) {
    }
    std::remove(options_.output.c_str());
    throw;
  }
}

Recorder::~Recorder() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "naoloop record: %s\n", e.what());
  }
}

void Recorder::enqueue(std::size_t topic_index, Item item, bool reliable) {
  TopicState& state = *impl_->topics[topic_index];
  ++state.received;
  const std::size_t bytes = item.payload.cdr.size();
  std::unique_lock<std::mutex> lock(impl_->mutex);
  const auto full = [&] {
    return impl_->queued_bytes + bytes > options_.queue_limit_bytes && !impl_->queue.empty();
  };
  if (reliable) {
    // Wait for room: the reliable writer slows down instead of losing samples. Bounded waits so
    // that close() is never held up by a listener.
    while (full() && accepting_) impl_->room.wait_for(lock, std::chrono::milliseconds(50));
  }
  if (!accepting_ || full()) {
    ++state.dropped;
    return;
  }
  impl_->queued_bytes += bytes;
  impl_->queue.push_back(std::move(item));
  lock.unlock();
  impl_->wake_writer.notify_one();
}

void Recorder::writer_loop() {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  while (true) {
    impl_->wake_writer.wait_for(lock, std::chrono::milliseconds(100),
                                [&] { return impl_->stop_writer || !impl_->queue.empty(); });
    if (impl_->queue.empty()) {
      if (impl_->stop_writer) return;
      if (impl_->error.empty()) {
        lock.unlock();
        try {
          impl_->mcap->flush_if_older(realtime_ns());
          file_bytes_ = impl_->mcap->size_estimate();
        } catch (const std::exception& e) {
          lock.lock();
          impl_->error = e.what();
          accepting_ = false;
          continue;
        }
        lock.lock();
      }
      continue;
    }
    Item item = std::move(impl_->queue.front());
    impl_->queue.pop_front();
    impl_->queued_bytes -= item.payload.cdr.size();
    const bool failed = !impl_->error.empty();
    lock.unlock();
    impl_->room.notify_all();
    if (!failed && !limit_reached_) {
      try {
        write_item(item);
      } catch (const std::exception& e) {
        lock.lock();
        impl_->error = e.what();
        accepting_ = false;
        continue;
      }
    }
    lock.lock();
  }
}

std::uint64_t Recorder::native_messages_written() const {
  return impl_->native ? impl_->native->messages_written() : 0;
}

void Recorder::write_item(Item& item) {
  auto& mcap = *impl_->mcap;
  TopicState& state = *impl_->topics[item.topic];
  if (options_.max_size_bytes > 0 &&
      mcap.size_estimate() + item.payload.cdr.size() > options_.max_size_bytes) {
    limit_reached_ = true;
    accepting_ = false;
    ++state.dropped;
    return;
  }
  if (state.channel_id == 0) {
    const std::string type_name(state.spec.type_name);
    auto schema = impl_->schema_ids.find(type_name);
    if (schema == impl_->schema_ids.end()) {
      const auto id = mcap.add_schema(type_name, "omgidl", recording::omgidl_schema(type_name));
      schema = impl_->schema_ids.emplace(type_name, id).first;
    }
    std::map<std::string, std::string> metadata = impl_->qos_book.qos_of(item.writer_guid);
    metadata["qos_source"] = metadata.empty() ? "catalogue" : "discovery";
    metadata["dds_type"] = type_name;
    metadata["writer_profile"] = std::string(state.spec.writer_profile);
    metadata["writer_guid"] = item.writer_guid;
    state.channel_id =
        mcap.add_channel(schema->second, std::string(state.spec.name), "cdr", std::move(metadata));
  }
  const std::size_t size = item.payload.cdr.size();
  if (impl_->native) {  // the native channels read the payload after it is written: copied
    mcap.write(state.channel_id, item.sequence, item.log_time_ns, item.publish_time_ns,
               item.payload.cdr.data(), size);
    impl_->native->write(state.spec.name, item.payload.cdr.data(), size, item.log_time_ns,
                         item.publish_time_ns);
  } else {  // handed over: a compression worker copies it into its chunk
    mcap.write(state.channel_id, item.sequence, item.log_time_ns, item.publish_time_ns,
               std::move(item.payload.cdr));
  }
  ++state.written;
  ++messages_written_;
  payload_bytes_written_ += size;
  file_bytes_ = mcap.size_estimate();
}

void Recorder::close() {
  if (closed_) return;
  closed_ = true;
  accepting_ = false;
  impl_->room.notify_all();
  for (auto& topic : impl_->topics) topic->reader.reset();
  impl_->participant.reset();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop_writer = true;
  }
  impl_->wake_writer.notify_all();
  if (impl_->writer.joinable()) impl_->writer.join();
  impl_->mcap->close();
  file_bytes_ = impl_->mcap->size_estimate();
  const std::string error = this->error();
  if (!error.empty()) throw std::runtime_error("recording to " + options_.output + " failed: " + error);
}

std::string Recorder::error() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->error;
}

std::vector<RecordedTopic> Recorder::topics() const {
  std::vector<RecordedTopic> out;
  for (const auto& t : impl_->topics) {
    RecordedTopic r;
    r.topic = std::string(t->spec.name);
    r.type_name = std::string(t->spec.type_name);
    r.reliable = t->reliable;
    r.received = t->received;
    r.dropped = t->dropped;
    r.written = t->written;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace naoloop::dds
