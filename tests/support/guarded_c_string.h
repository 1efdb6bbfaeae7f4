// A copy of a text whose terminating NUL is the last readable byte before an inaccessible page, so a
// parser that reads past the end of a C string faults at once, whatever memory lies after it. (On
// the heap an over-read reads what earlier inputs left there, and is caught only by luck.)
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string_view>

namespace naoloop::test {

class GuardedCString {
 public:
  explicit GuardedCString(std::string_view text) {
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    const std::size_t bytes = text.size() + 1;
    readable_ = (bytes + page - 1) / page * page;
    mapped_ = readable_ + page;
    void* base = ::mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED) std::abort();
    base_ = static_cast<char*>(base);
    if (::mprotect(base_ + readable_, page, PROT_NONE) != 0) std::abort();
    text_ = base_ + readable_ - bytes;
    std::memcpy(text_, text.data(), text.size());
    text_[text.size()] = '\0';
  }
  ~GuardedCString() { ::munmap(base_, mapped_); }
  GuardedCString(const GuardedCString&) = delete;
  GuardedCString& operator=(const GuardedCString&) = delete;

  const char* c_str() const { return text_; }

 private:
  char* base_ = nullptr;
  char* text_ = nullptr;
  std::size_t readable_ = 0;
  std::size_t mapped_ = 0;
};

}  // namespace naoloop::test
