// MCAP reading (common/platform/recording/mcap_reader.cpp): open through the summary, verify the whole
// file, and read every message through the indexes.
#include "fuzz/fuzz_support.h"
#include "platform/recording/mcap_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("input.mcap");
  const std::string& path = file.write(data, size);
  naoloop::fuzz::refuse_or_accept([&] {
    const naoloop::recording::McapReader reader(path);
    reader.verify();
    std::size_t bytes = 0;
    reader.for_each_message({}, [&bytes](const naoloop::recording::MessageView& m) { bytes += m.size; });
  });
  return 0;
}
