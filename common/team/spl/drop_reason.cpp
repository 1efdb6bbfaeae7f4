#include "team/spl/drop_reason.h"

namespace naoloop::spl {

const char* drop_reason_name(DropReason reason) {
  switch (reason) {
    case DropReason::kTruncated:
      return "truncated";
    case DropReason::kWrongSize:
      return "wrong_size";
    case DropReason::kBadHeader:
      return "bad_header";
    case DropReason::kOldVersion:
      return "old_version";
    case DropReason::kNewerVersion:
      return "newer_version";
    case DropReason::kForeignTeam:
      return "foreign_team";
    case DropReason::kBadPlayer:
      return "bad_player";
    case DropReason::kFieldRange:
      return "field_range";
    case DropReason::kNotFinite:
      return "not_finite";
    case DropReason::kStale:
      return "stale";
  }
  return "unknown";
}

std::uint64_t DropCounters::total() const {
  std::uint64_t sum = 0;
  for (const auto c : counts_) sum += c;
  return sum;
}

std::string DropCounters::summary() const {
  std::string text;
  for (std::size_t i = 0; i < kDropReasonCount; ++i) {
    if (counts_[i] == 0) continue;
    if (!text.empty()) text += ' ';
    text += drop_reason_name(static_cast<DropReason>(i));
    text += '=' + std::to_string(counts_[i]);
  }
  return text.empty() ? "none" : text;
}

}  // namespace naoloop::spl
