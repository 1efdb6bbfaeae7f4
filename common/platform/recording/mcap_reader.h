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

#include "platform/recording/mcap_types.h"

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

// Bytes of the input's data section that recovery could not use.
struct DroppedRange {
  std::uint64_t begin = 0;     // offset in the input
  std::uint64_t end = 0;       // the next sound record (or the end of the file)
  std::uint64_t chunks = 0;    // chunk records in the range (1 when a chunk itself is unreadable)
  std::uint64_t messages = 0;  // messages lost with it, as far as its message indexes tell
  std::string reason;          // what was wrong with the record at `begin`
};

struct RecoveryReport {
  std::uint64_t messages = 0;          // messages in the recovered file
  std::uint64_t chunks = 0;            // complete chunks kept
  std::uint64_t bytes_kept = 0;        // of the input's data section
  std::uint64_t bytes_dropped = 0;     // in `dropped`
  std::uint64_t messages_dropped = 0;  // known lost: in dropped chunks and on dropped channels
  std::vector<DroppedRange> dropped;   // unreadable ranges, in file order (a torn end is the last)
  // Schemas and channels left out, each with why ("schema 1 (a::B) has no name", "channel 2 (/c)
  // refers to schema 1, which was dropped"), and the count of messages on such channels.
  std::vector<std::string> dropped_records;
  bool rebuilt_last_indexes = false;  // the last chunk's message indexes were missing and were rebuilt
  bool input_was_finished = false;    // the input already had its Data End record
};

// Copies every sound record of `input` (a finished file, a .part file cut short, or a file with
// corrupt records): after a record that is cut short, does not parse or fails its CRC, it
// continues at the next sound record (a chunk whose CRC matches, a well-formed Schema, Channel
// or Message Index record, or Data End). Schemas that are not well-formed are left out, and so are
// channels whose schema is missing and messages whose channel is; every chunk's message indexes
// are written anew, and a fresh summary and footer appended. Writes `output` via
// `output + ".recovering"`. Throws McapError if `input` does not even hold the magic and the header.
RecoveryReport recover(const std::string& input, const std::string& output);

}  // namespace naoloop::recording
