// Samples JSON (common/calibration/core/samples.cpp): parse_samples_json on the raw text.
#include "calibration/core/samples.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  naoloop::fuzz::refuse_or_accept(
      [&] { naoloop::calibration::parse_samples_json(naoloop::fuzz::as_text(data, size), "fuzz.json"); });
  return 0;
}
