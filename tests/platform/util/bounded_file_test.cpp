// A file read whole under a limit (bounded_file.h): regular files are refused by their size,
// pipes are read up to one byte past the limit.
#include "platform/util/bounded_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "platform/util/input_error.h"

namespace naoloop::util {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("naoloop-bounded-file-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

std::string refusal(const std::string& path, std::uint64_t max_bytes) {
  try {
    read_bounded_file(path, max_bytes, "test", "kTestLimit");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Writes `text` into the FIFO `path` from a thread of its own (the reader opens the other end).
std::thread feed_fifo(const fs::path& path, std::string text) {
  EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
  return std::thread([path, text] {
    std::ofstream out(path, std::ios::binary);
    out << text;
  });
}

TEST(BoundedFile, ARegularFileIsReadWholeOrRefusedByItsSize) {
  Scratch s;
  const fs::path file = s.dir / "f.txt";
  std::ofstream(file) << "0123456789";
  EXPECT_EQ(read_bounded_file(file.string(), 10, "test", "kTestLimit"), "0123456789");
  const std::string why = refusal(file.string(), 9);
  EXPECT_NE(why.find("the test file has 10 bytes, more than the 9 allowed (kTestLimit)"), std::string::npos)
      << why;
  EXPECT_NE(refusal((s.dir / "missing").string(), 9).find("cannot read the test file"), std::string::npos);
}

TEST(BoundedFile, APipeIsReadToItsEndOrRefusedOneBytePastTheLimit) {
  Scratch s;
  std::thread writer = feed_fifo(s.dir / "short", std::string(100000, 'x'));  // more than one block
  EXPECT_EQ(read_bounded_file((s.dir / "short").string(), 100000, "test", "kTestLimit").size(), 100000u);
  writer.join();
  writer = feed_fifo(s.dir / "long", std::string(100001, 'x'));
  const std::string why = refusal((s.dir / "long").string(), 100000);
  writer.join();
  EXPECT_NE(why.find("has more than 100000 bytes"), std::string::npos) << why;
}

}  // namespace
}  // namespace naoloop::util
