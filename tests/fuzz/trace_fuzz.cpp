// Gaze trace files (CSV with a display header): parsed, and what parses is
// written back and read again, which must give the same trace (the format
// promises exact replay).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/gaze/trace_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace fovea;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto trace = gaze::parseTrace(fuzz::asText(data, size), "input.csv");
  if (!trace) {
    FUZZ_CHECK(!trace.error().message.empty());
    return 0;
  }
  double previous = 0.0;
  for (const gaze::TraceSample& sample : trace->samples) {
    FUZZ_CHECK(std::isfinite(sample.timeSec) && sample.timeSec >= previous);
    previous = sample.timeSec;
  }
  auto again = gaze::parseTrace(gaze::formatTrace(*trace), "formatted.csv");
  FUZZ_CHECK(again.has_value());
  FUZZ_CHECK(*again == *trace);
  return 0;
}
