// Records the project's topics into an MCAP file, sample bytes exactly as they crossed the wire.
//
// READS every selected topic of the catalogue (topics.h) with the topic's own reader profile, so
// the recorder is reliable where the topic is reliable and best effort on the sensor streams.
// WRITES one MCAP file (mcap_writer.h): one schema per type (the IDL, encoding "omgidl"), one
// channel per topic (message encoding "cdr") created when its first sample arrives, with the QoS
// its writer announced in discovery as channel metadata:
//   dds_type, writer_profile, reliability, durability, ownership, writer_guid, qos_source
// Each message's log time is when the recorder received it, its publish time the writer's source
// timestamp, its sequence the low 32 bits of the writer's sequence number.
//
// With `foxglove_native`, the Foxglove-native channels of common/platform/foxglove are written
// too (native_recording.h): images, corners, the field, the calibration's progress.
//
// Samples are queued by the listener threads and written (compressed) by one writer thread. When
// the queue holds more than `queue_limit_bytes`, best-effort samples are dropped (and counted);
// reliable ones wait for room, which slows reliable writers down instead of losing their samples.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "platform/dds/dds_options.h"
#include "platform/dds/topics.h"
#include "platform/recording/mcap_writer.h"

namespace naoloop::dds {

struct RecorderOptions {
  std::string output;                // the .mcap path; written as <output>.part until close()
  std::vector<std::string> topics;   // full or short names; empty: every project topic
  std::vector<std::string> exclude;  // full or short names left out
  std::uint64_t max_size_bytes = 0;  // stop taking samples once the file reaches this (0: no limit)
  std::size_t queue_limit_bytes = 256u << 20;
  bool foxglove_native = false;  // also the Foxglove-native channels (naoloop record --foxglove)
  recording::McapWriterOptions mcap;
};

struct RecordedTopic {
  std::string topic;
  std::string type_name;
  bool reliable = false;  // the recorder's reader is reliable
  std::uint64_t received = 0;
  std::uint64_t dropped = 0;  // best-effort samples the full queue (or the size limit) turned away
  std::uint64_t written = 0;
};

// The catalogue's topics named by `include` (all if empty) minus `exclude`; throws
// std::invalid_argument naming an unknown topic.
std::vector<TopicSpec> select_topics(const std::vector<std::string>& include,
                                     const std::vector<std::string>& exclude);

class Recorder {
 public:
  // Creates the participant, the file and one reader per selected topic; throws on failure
  // (std::invalid_argument for a bad topic name, McapError for the file, runtime_error for DDS).
  Recorder(const DdsOptions& dds, RecorderOptions options,
           const std::string& participant_name = "naoloop-record");
  // Calls close(); errors are printed, not thrown.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Stops the readers, writes every queued sample, finishes the file and renames it to `output`.
  void close();

  // True once the file reached max_size_bytes: the recorder takes no more samples.
  bool limit_reached() const { return limit_reached_; }
  // Set if the writer thread failed (e.g. the disk is full); the recorder takes no more samples.
  std::string error() const;

  std::vector<RecordedTopic> topics() const;
  // Selected topics that cannot be recorded (their type is missing from dds/raw_topics.cpp).
  const std::vector<std::string>& skipped() const { return skipped_; }
  std::uint64_t messages_written() const { return messages_written_; }
  // The Foxglove-native messages written (foxglove_native); read it after close().
  std::uint64_t native_messages_written() const;
  std::uint64_t payload_bytes_written() const { return payload_bytes_written_; }
  std::uint64_t file_bytes() const { return file_bytes_; }
  const std::string& output() const { return options_.output; }

 private:
  struct Impl;
  struct Item;
  struct TopicState;

  void enqueue(std::size_t topic_index, Item item, bool reliable);
  void writer_loop();
  void write_item(Item& item);

  RecorderOptions options_;
  std::vector<std::string> skipped_;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> accepting_{true};
  std::atomic<bool> limit_reached_{false};
  std::atomic<std::uint64_t> messages_written_{0};
  std::atomic<std::uint64_t> payload_bytes_written_{0};
  std::atomic<std::uint64_t> file_bytes_{0};
  bool closed_ = false;
};

}  // namespace naoloop::dds
