// Reads a finished MCAP file through its summary and indexes, verifies it, and recovers files
// that were cut short (a recorder killed before close()).
//
//   McapReader reader("session.mcap");
//   reader.for_each_message({"naoloop/calibration_sample"}, [](const MessageView& m) { ... });
//
// Messages of typed topics are easiest through cdr_decode.h (for_each_decoded<PubSubType>).
// The reader handles chunked, indexed files (as this library and the common MCAP writers produce);
// messages outside chunks are not visited.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "recording/mcap_types.h"

namespace naoloop::recording {

class McapReader {
 public:
  // Opens `path` and reads its header, footer and summary (checking the summary CRC). Throws
  // McapError if the file is not a finished MCAP file.
  explicit McapReader(const std::string& path);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const { return path_; }
  std::uint64_t file_size() const { return file_size_; }
  const Header& header() const { return header_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const Statistics& statistics() const { return statistics_; }
  bool has_statistics() const { return has_statistics_; }

  // The channel recorded for `topic`, or nullptr.
  const Channel* channel_for_topic(std::string_view topic) const;
  const Schema* schema_of(const Channel& channel) const;

  using MessageCallback = std::function<void(const MessageView&)>;
  // Calls `callback` for every message on `topics` (every topic if empty) in log-time order (equal
  // times in file order), located through the message indexes; chunks that overlap in time are
  // merged. Each chunk's CRC is checked; a mismatch or a bad index throws McapError.
  void for_each_message(const std::vector<std::string>& topics, const MessageCallback& callback) const;
  // The same, until `callback` returns false; returns false if it stopped early.
  bool for_each_message_while(const std::vector<std::string>& topics,
                              const std::function<bool(const MessageView&)>& callback) const;

  struct Verification {
    std::uint64_t messages = 0;  // counted in the chunks
    std::uint64_t chunks = 0;
    std::vector<std::string> problems;  // empty when the file is sound
    bool ok() const { return problems.empty(); }
  };
  // Reads the whole file: data section CRC, every chunk's CRC, every message index entry, the
  // chunk indexes and the statistics against what the chunks hold.
  Verification verify() const;

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t file_size_ = 0;
  Header header_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics statistics_;
  bool has_statistics_ = false;
  std::uint64_t summary_start_ = 0;
  std::uint32_t data_section_crc_ = 0;
};

struct RecoveryReport {
  std::uint64_t messages = 0;         // messages in the recovered file
  std::uint64_t chunks = 0;           // complete chunks kept
  std::uint64_t bytes_kept = 0;       // of the input's data section
  std::uint64_t bytes_dropped = 0;    // torn or unreadable bytes after the last good record
  bool rebuilt_last_indexes = false;  // the last chunk's message indexes were missing and were rebuilt
  bool input_was_finished = false;    // the input already had its Data End record
};

// Copies every complete record of `input` (a finished file or a .part file cut short) up to the
// last chunk that decompresses and passes its CRC, rebuilds message indexes where the cut fell
// among them, and appends a fresh summary and footer; writes `output` via `output + ".recovering"`.
// Throws McapError if `input` does not even hold the magic and the header.
RecoveryReport recover(const std::string& input, const std::string& output);

}  // namespace naoloop::recording
