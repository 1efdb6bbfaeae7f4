// `naoloop view`: the project's topics live in Foxglove, over the Foxglove WebSocket protocol.
//
// READS every selected topic of the catalogue (topic_glob.h) as raw CDR (raw_topics.h), with the
// topic's own reader profile.
// WRITES nothing to DDS: the server is read-only (common/platform/foxglove_ws/server.h).
// SERVES one channel per topic (encoding "cdr", its IDL as schema, "omgidl": the schemas
// recordings carry), advertised as soon as the topic has a writer, and the Foxglove-native
// channels built from them (common/platform/foxglove/native_converter.h: images, corners, the
// field, the calibration's progress), advertised with their first message.
//
// A sample is handed to the server on the DDS listener thread without being copied or converted
// (the server only queues it); conversion to native messages runs on a thread of its own behind a
// bounded queue (the oldest samples dropped, counted), and a native message is built only while a
// client subscribes to its channel. Nothing a client does can hold up a DDS reader.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "platform/dds/dds_options.h"
#include "platform/foxglove_ws/server.h"

namespace naoloop::dds {

struct LiveViewOptions {
  foxglove_ws::ServerOptions server;
  std::vector<std::string> topic_globs;  // empty: every project topic
  bool native_channels = true;
  std::size_t native_queue_samples = 64;  // samples waiting for conversion
};

struct LiveTopicStats {
  std::string topic;
  bool advertised = false;
  std::uint64_t received = 0;
  std::uint64_t lost = 0;  // samples the DDS reader reports lost (sample lost status)
};

struct LiveViewStats {
  foxglove_ws::ServerStats server;
  std::vector<LiveTopicStats> topics;
  std::uint64_t native_messages = 0;
  std::uint64_t native_samples_dropped = 0;  // the conversion queue was full
  std::uint64_t native_channels = 0;
};

class LiveView {
 public:
  // Starts the server, then the readers; throws std::invalid_argument for a bad glob or address,
  // std::runtime_error if it cannot listen or DDS fails.
  LiveView(const DdsOptions& dds, LiveViewOptions options,
           const std::string& participant_name = "naoloop-view");
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  std::uint16_t port() const;
  // Advertises the topics that have writers now; call it now and then (a topic is advertised at
  // its first sample anyway).
  void advertise_discovered();
  LiveViewStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naoloop::dds
