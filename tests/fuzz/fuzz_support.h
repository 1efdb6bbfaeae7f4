// Shared by the fuzz targets: the input as a file for loaders that take only a path, and the one
// rule for what a parser may do with hostile input.
//
// A target passes the input to a parser; the parser may return or throw a std::exception (that is
// how bad input is refused). Anything else is a finding: a sanitizer report, an abort, an
// exception of another type, a hang (-timeout) or an allocation beyond -malloc_limit_mb.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace naoloop::fuzz {

// One memory file per process, rewritten for every input, so nothing is left on disk and runs do
// not depend on each other. path() names it for open(2) and every loader built on it.
class InputFile {
 public:
  explicit InputFile(const char* name) : fd_(::memfd_create(name, MFD_CLOEXEC)) {
    if (fd_ < 0) std::abort();
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }

  // Replaces the file's contents with `data` and returns its path.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) std::abort();
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      if (n <= 0) std::abort();
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }

  const std::string& path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `parse`, accepting a std::exception as the parser's refusal of bad input.
template <typename Fn>
void refuse_or_accept(Fn&& parse) {
  try {
    parse();
  } catch (const std::exception&) {
  }
}

}  // namespace naoloop::fuzz
