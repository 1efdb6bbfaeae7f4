// MCAP recovery (common/platform/recording/mcap_reader.cpp): recover() of any input, then the recovered
// file must open and verify as sound.
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_support.h"
#include "platform/recording/mcap_reader.h"

namespace {

// The recovered file and recovery's temporary, one pair per process, removed at exit.
struct OutputFile {
  std::string path = "/dev/shm/naoloop-fuzz-recovered-" + std::to_string(::getpid()) + ".mcap";
  ~OutputFile() {
    std::remove(path.c_str());
    std::remove((path + ".recovering").c_str());
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("input.mcap");
  static const OutputFile output;
  const std::string& path = file.write(data, size);
  bool recovered = false;
  naoloop::fuzz::refuse_or_accept([&] {
    naoloop::recording::recover(path, output.path);
    recovered = true;
  });
  if (recovered) {
    // What recovery writes is sound by construction: a reader that refuses it is a finding.
    const naoloop::recording::McapReader reader(output.path);
    if (!reader.verify().ok()) std::abort();
    reader.for_each_message({}, [](const naoloop::recording::MessageView&) {});
  }
  return 0;
}
