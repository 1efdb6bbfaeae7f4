// Why an incoming packet was dropped, and a counter per reason.
//
// Every packet from the network is hostile until proven otherwise: a parser returns either the
// decoded value or one reason (and the field at fault), never a half-trusted value.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>

namespace naoloop::spl {

enum class DropReason : std::uint8_t {
  kTruncated,     // shorter than the layout
  kWrongSize,     // longer than the layout (or over the 128-byte team message limit)
  kBadHeader,     // magic bytes are not this protocol's
  kOldVersion,    // an older struct version
  kNewerVersion,  // a version this code does not know
  kForeignTeam,   // another team's packet (or a GameController packet without our team)
  kBadPlayer,     // player number outside 1..players of the team, or our own message echoed back
  kFieldRange,    // an enumeration or number outside its documented range
  kNotFinite,     // NaN or infinity where a number is expected
  kStale,         // an old sequence number from a sender already heard with a newer one
};
inline constexpr std::size_t kDropReasonCount = 10;

// "truncated", "wrong_size", ... (the keys of the counters in JSON and logs).
const char* drop_reason_name(DropReason reason);

// The result of parsing one packet: a value, or why it was refused and which field.
template <typename T>
struct Parsed {
  bool ok = false;
  T value{};
  DropReason reason = DropReason::kTruncated;
  std::string field;  // the offending field ("" for size and header problems)

  static Parsed accept(T v) {
    Parsed p;
    p.ok = true;
    p.value = std::move(v);
    return p;
  }
  static Parsed refuse(DropReason reason, std::string field = "") {
    Parsed p;
    p.reason = reason;
    p.field = std::move(field);
    return p;
  }
};

class DropCounters {
 public:
  void count(DropReason reason) { ++counts_[static_cast<std::size_t>(reason)]; }
  std::uint64_t get(DropReason reason) const { return counts_[static_cast<std::size_t>(reason)]; }
  std::uint64_t total() const;
  // "truncated=2 bad_header=1" (only the reasons that occurred; "none" if nothing was dropped).
  std::string summary() const;

 private:
  std::array<std::uint64_t, kDropReasonCount> counts_{};
};

}  // namespace naoloop::spl
