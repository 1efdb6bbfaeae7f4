#include "platform/dds/live_view.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "platform/dds/participant.h"
#include "platform/dds/raw_topics.h"
#include "platform/dds/topic_glob.h"
#include "platform/foxglove/native_converter.h"
#include "platform/recording/idl_schema.h"

namespace naoloop::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using foxglove_ws::Payload;

std::uint64_t realtime_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

struct TopicState {
  TopicSpec spec;
  bool converts = false;
  std::unique_ptr<RawReader> reader;
  std::mutex advertise_mutex;
  std::atomic<std::uint32_t> channel{0};  // 0: not advertised yet
  std::atomic<std::uint64_t> received{0};
};

// The native channels' conversion, on its own thread behind a bounded queue.
class NativeFeed {
 public:
  NativeFeed(foxglove_ws::Server& server, std::size_t max_samples)
      : server_(server), max_samples_(max_samples) {
    thread_ = std::thread([this] { run(); });
  }
  ~NativeFeed() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }

  // Queues a sample, dropping the oldest waiting one if the queue is full (never blocks long).
  void push(std::string_view topic, Payload payload, std::uint64_t log_time_ns) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.size() >= max_samples_) {
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back({topic, std::move(payload), log_time_ns});
    }
    wake_.notify_one();
  }

  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t messages() const { return messages_; }
  std::uint64_t channels() const { return channels_; }

 private:
  struct Item {
    std::string_view topic;
    Payload payload;
    std::uint64_t log_time_ns;  // the sample's: a native message carries the time its sample arrived
  };

  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      Item item = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      convert(item);
      lock.lock();
    }
  }

  void convert(const Item& item) {
    // A channel is advertised when its first message is built; after that a message is built
    // only while someone subscribes to it.
    const auto wanted = [this](const foxglove::NativeChannel& channel) {
      const auto it = ids_.find(&channel);
      return it == ids_.end() || server_.has_subscribers(it->second);
    };
    const auto sink = [this, &item](const foxglove::NativeMessage& message) {
      auto it = ids_.find(message.channel);
      if (it == ids_.end()) {
        const auto& c = *message.channel;
        const std::uint32_t id = server_.add_channel(
            {c.topic, foxglove::kJsonEncoding, c.schema_name, c.schema, foxglove::kJsonSchemaEncoding});
        it = ids_.emplace(message.channel, id).first;
        ++channels_;
      }
      const auto* bytes = reinterpret_cast<const std::uint8_t*>(message.json.data());
      server_.publish(it->second, item.log_time_ns,
                      std::make_shared<const std::vector<std::uint8_t>>(bytes, bytes + message.json.size()));
      ++messages_;
    };
    try {
      converter_.convert(item.topic, item.payload->data(), item.payload->size(), wanted, sink);
    } catch (const std::exception&) {
      ++dropped_;  // a sample no native message can be made of is lost to the native channels only
    }
  }

  foxglove_ws::Server& server_;
  std::size_t max_samples_;
  foxglove::NativeConverter converter_;                          // conversion thread only
  std::map<const foxglove::NativeChannel*, std::uint32_t> ids_;  // conversion thread only
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Item> queue_;
  bool stop_ = false;
  std::atomic<std::uint64_t> dropped_{0}, messages_{0}, channels_{0};
  std::thread thread_;
};

}  // namespace

struct LiveView::Impl {
  Impl(const DdsOptions& dds, LiveViewOptions view_options, const std::string& participant_name)
      : options(std::move(view_options)),
        selected(topics_matching(options.topic_globs)),  // a bad glob fails before anything starts
        server(options.server),
        participant(dds, participant_name),
        native(options.native_channels ? std::make_unique<NativeFeed>(server, options.native_queue_samples)
                                       : nullptr) {
    for (const auto& spec : selected) {
      if (!has_raw_type(spec.type_name)) continue;
      auto state = std::make_unique<TopicState>();
      state->spec = spec;
      state->converts = native != nullptr && foxglove::NativeConverter::converts(spec.name);
      topics.push_back(std::move(state));
    }
    for (auto& state : topics) {
      TopicState* s = state.get();
      s->reader = std::make_unique<RawReader>(
          participant, s->spec,
          [this, s](RawPayload& raw, const fdds::SampleInfo& info) { on_sample(*s, raw, info); });
    }
  }

  ~Impl() {
    for (auto& state : topics) state->reader.reset();  // no callback after this
    native.reset();
    server.stop();
  }

  void on_sample(TopicState& state, RawPayload& raw, const fdds::SampleInfo& info) {
    ++state.received;
    const std::uint32_t channel = advertise(state);
    std::uint64_t log_time_ns = to_ns(info.reception_timestamp);
    if (log_time_ns == 0) log_time_ns = realtime_ns();
    const Payload payload = std::make_shared<const std::vector<std::uint8_t>>(std::move(raw.cdr));
    server.publish(channel, log_time_ns, payload);
    if (state.converts) native->push(state.spec.name, payload, log_time_ns);
  }

  std::uint32_t advertise(TopicState& state) {
    std::uint32_t channel = state.channel.load();
    if (channel != 0) return channel;
    std::lock_guard<std::mutex> lock(state.advertise_mutex);
    channel = state.channel.load();
    if (channel != 0) return channel;
    const std::string type_name(state.spec.type_name);
    channel = server.add_channel(
        {std::string(state.spec.name), "cdr", type_name, recording::omgidl_schema(type_name), "omgidl"});
    state.channel.store(channel);
    return channel;
  }

  LiveViewOptions options;
  std::vector<TopicSpec> selected;
  foxglove_ws::Server server;
  Participant participant;
  std::unique_ptr<NativeFeed> native;
  std::vector<std::unique_ptr<TopicState>> topics;
};

LiveView::LiveView(const DdsOptions& dds, LiveViewOptions options, const std::string& participant_name)
    : impl_(std::make_unique<Impl>(dds, std::move(options), participant_name)) {}

LiveView::~LiveView() = default;

std::uint16_t LiveView::port() const { return impl_->server.port(); }

void LiveView::advertise_discovered() {
  for (auto& state : impl_->topics) {
    if (state->channel.load() == 0 && state->reader->matched_writers() > 0) impl_->advertise(*state);
  }
}

LiveViewStats LiveView::stats() const {
  LiveViewStats s;
  s.server = impl_->server.stats();
  for (const auto& state : impl_->topics) {
    fdds::SampleLostStatus lost;
    state->reader->get().get_sample_lost_status(lost);
    s.topics.push_back({std::string(state->spec.name), state->channel.load() != 0, state->received.load(),
                        static_cast<std::uint64_t>(lost.total_count)});
  }
  if (impl_->native) {
    s.native_messages = impl_->native->messages();
    s.native_samples_dropped = impl_->native->dropped();
    s.native_channels = impl_->native->channels();
  }
  return s;
}

}  // namespace naoloop::dds
